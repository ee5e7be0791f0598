# libcdt and libcgraph as static libraries, from Debian's source package of graphviz (fetched
# once into the build folder by scripts/graphviz-source), for the static stn: Debian ships them
# only shared. Defines stn_cgraph, which the drawing layer links, with the headers as
# <graphviz/cgraph.h> like the system's.
set(STN_GRAPHVIZ_DIR ${CMAKE_BINARY_DIR}/graphviz)
execute_process(
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/graphviz-source ${STN_GRAPHVIZ_DIR}
  RESULT_VARIABLE fetched)
if(NOT fetched EQUAL 0)
  message(FATAL_ERROR "could not fetch graphviz's sources for the static build "
                      "(configure with -DSTN_STATIC=OFF to link the system's libcgraph)")
endif()
set(gv ${STN_GRAPHVIZ_DIR}/graphviz-2.42.2/lib)
file(READ ${STN_GRAPHVIZ_DIR}/graphviz-2.42.2/DEBIAN_VERSION STN_GRAPHVIZ_VERSION)
string(STRIP "${STN_GRAPHVIZ_VERSION}" STN_GRAPHVIZ_VERSION)

find_package(BISON REQUIRED)
find_package(FLEX REQUIRED)
enable_language(C)

# The generated parser and scanner renamed as graphviz's own build does (yy to aag).
set(generated ${CMAKE_BINARY_DIR}/graphviz/generated)
file(MAKE_DIRECTORY ${generated}/graphviz)
add_custom_command(
  OUTPUT ${generated}/grammar.c ${generated}/grammar.h
  COMMAND ${BISON_EXECUTABLE} -y -d -o ${generated}/grammar.c ${gv}/cgraph/grammar.y
  COMMAND ${CMAKE_COMMAND} -DFILES=${generated}/grammar.c\;${generated}/grammar.h
          -P ${PROJECT_SOURCE_DIR}/cmake/rename_yy.cmake
  DEPENDS ${gv}/cgraph/grammar.y ${PROJECT_SOURCE_DIR}/cmake/rename_yy.cmake
  VERBATIM)
add_custom_command(
  OUTPUT ${generated}/scan.c
  COMMAND ${FLEX_EXECUTABLE} -o ${generated}/scan.c ${gv}/cgraph/scan.l
  COMMAND ${CMAKE_COMMAND} -DFILES=${generated}/scan.c -P ${PROJECT_SOURCE_DIR}/cmake/rename_yy.cmake
  DEPENDS ${gv}/cgraph/scan.l ${PROJECT_SOURCE_DIR}/cmake/rename_yy.cmake
  VERBATIM)
# The little of autoconf's config.h that cdt and cgraph read.
file(CONFIGURE OUTPUT ${generated}/config.h
     CONTENT "#define HAVE_UNISTD_H 1\n#define HAVE_STRCASECMP 1\n#define PACKAGE_VERSION \"2.42.2\"\n")
foreach(header cgraph/cgraph.h cdt/cdt.h)
  configure_file(${gv}/${header} ${generated}/graphviz/ COPYONLY)
endforeach()

file(GLOB cdt_sources ${gv}/cdt/*.c)
set(cgraph_sources agerror agxbuf apply attr edge flatten graph id imap io mem node obj pend rec
                   refstr subg utils write)
list(TRANSFORM cgraph_sources PREPEND ${gv}/cgraph/)
list(TRANSFORM cgraph_sources APPEND .c)
add_library(stn_cgraph STATIC ${cdt_sources} ${cgraph_sources} ${generated}/grammar.c
                              ${generated}/scan.c)
target_include_directories(stn_cgraph PRIVATE ${generated} ${gv}/cdt ${gv}/cgraph
                           INTERFACE $<BUILD_INTERFACE:${generated}>)
target_compile_definitions(stn_cgraph PRIVATE HAVE_CONFIG_H YY_NO_UNISTD_H _BLD_cgraph _BLD_cdt)
# Not our code: its warnings are graphviz's business.
target_compile_options(stn_cgraph PRIVATE -w)
# Graphviz's C files are written one unit each (file-scope statics of the same names).
set_target_properties(stn_cgraph PROPERTIES POSITION_INDEPENDENT_CODE ON UNITY_BUILD OFF)
