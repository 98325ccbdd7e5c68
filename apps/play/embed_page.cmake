# Turns the page (data/play/index.html) into a C++ header with one raw string, so the ltt
# binary serves it without reading any file at run time.
# Usage: cmake -DIN=index.html -DOUT=play_page.inc -P embed_page.cmake
file(READ "${IN}" page)
string(FIND "${page}" ")lttpage\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter )lttpage\"")
endif()
file(WRITE "${OUT}.tmp"
     "// Generated from data/play/index.html by embed_page.cmake: do not edit.\n"
     "#pragma once\n#include <string_view>\n"
     "namespace ltt::play {\n"
     "inline constexpr std::string_view kPlayPage = R\"lttpage(${page})lttpage\";\n"
     "}  // namespace ltt::play\n")
file(RENAME "${OUT}.tmp" "${OUT}")
