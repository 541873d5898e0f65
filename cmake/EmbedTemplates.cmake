# Writes OUTPUT, a C++ source defining idapbc::embedded_templates(): the text
# of every templates/*.mustache file, so that the installed tool does not
# depend on the source tree. Run as `cmake -P` with TEMPLATE_DIR and OUTPUT.
file(GLOB templates RELATIVE ${TEMPLATE_DIR} ${TEMPLATE_DIR}/*.mustache)
list(SORT templates)
set(body "")
foreach(t IN LISTS templates)
  file(READ ${TEMPLATE_DIR}/${t} text)
  string(APPEND body "      {\"${t}\", R\"idapbc_template(${text})idapbc_template\"},\n")
endforeach()
file(WRITE ${OUTPUT}.tmp
"// Generated from templates/*.mustache by cmake/EmbedTemplates.cmake.\n"
"#include \"codegen/templates.hpp\"\n\n"
"namespace idapbc {\n\n"
"const std::map<std::string, std::string>& embedded_templates() {\n"
"  static const std::map<std::string, std::string> texts = {\n${body}  };\n"
"  return texts;\n}\n\n}  // namespace idapbc\n")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.tmp)
