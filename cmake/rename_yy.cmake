# cmake -DFILES=a;b -P rename_yy.cmake: what graphviz's build does to cgraph's generated parser
# and scanner, so that they link with the rest of cgraph (names aag*, not yy*).
foreach(file IN LISTS FILES)
  file(READ ${file} text)
  string(REPLACE "yy" "aag" text "${text}")
  string(REPLACE "extern int isatty (int );" "" text "${text}")
  file(WRITE ${file} "${text}")
endforeach()
