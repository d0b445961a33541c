# Writes INPUT's text into OUTPUT as a C++ string, so a data file can ship inside the binary.
file(READ ${INPUT} content)
set(delim "toml_text")  # a raw-string delimiter is at most 16 characters
file(WRITE ${OUTPUT} "// Generated from ${INPUT}; edit that file, not this one.\n"
  "#include <string_view>\n"
  "namespace hydroride::studies {\n"
  "extern const std::string_view kReferenceTruckToml;\n"
  "const std::string_view kReferenceTruckToml = R\"${delim}(${content})${delim}\";\n"
  "}\n")
