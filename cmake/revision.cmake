# cmake -DSOURCE=dir -DOUT=file -P revision.cmake, at every build: writes the source revision
# (`git describe --always --dirty`, or "unknown" outside a git checkout) into OUT as
# STN_REVISION, rewriting it only when it changed, so that an unchanged tree rebuilds nothing.
execute_process(
  COMMAND git -C ${SOURCE} describe --always --dirty --abbrev=12
  OUTPUT_VARIABLE revision
  OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_QUIET
  RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR revision STREQUAL "")
  set(revision unknown)
endif()
set(text "#pragma once\n#define STN_REVISION \"${revision}\"\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
