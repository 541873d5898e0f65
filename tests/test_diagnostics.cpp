// format_diagnostic, InputError and edit_distance: the whole message, exactly.
#include <catch2/catch.hpp>

#include <string>

#include "spec/diagnostics.hpp"

using namespace idapbc;

TEST_CASE("a diagnostic has location, message, the line and a caret") {
  CHECK(format_diagnostic({"a.toml", 3, 5}, "boom", "abcdefg") ==
        "a.toml:3:5: error: boom\n"
        "    abcdefg\n"
        "        ^");
  CHECK(format_diagnostic({"a.toml", 3, 1}, "boom", "abc") ==
        "a.toml:3:1: error: boom\n"
        "    abc\n"
        "    ^");
}

TEST_CASE("the caret keeps the tabs of the line so it lines up") {
  CHECK(format_diagnostic({"a.toml", 1, 3}, "m", "\tx = 1") ==
        "a.toml:1:3: error: m\n"
        "    \tx = 1\n"
        "    \t ^");
}

TEST_CASE("unknown parts of the location are left out") {
  CHECK(format_diagnostic({"a.toml", 0, 0}, "cannot open the spec file", "") ==
        "a.toml: error: cannot open the spec file");
  CHECK(format_diagnostic({"a.toml", 4, 0}, "m", "line four") ==
        "a.toml:4: error: m\n"
        "    line four");
  CHECK(format_diagnostic({"", 2, 1}, "m", "") == "<input>:2:1: error: m");
}

TEST_CASE("a column past the end of the line puts the caret just after it") {
  CHECK(format_diagnostic({"a.toml", 1, 10}, "m", "ab") ==
        "a.toml:1:10: error: m\n"
        "    ab\n"
        "      ^");
}

TEST_CASE("InputError carries the formatted text, the bare message and the location") {
  const InputError e({"s.toml", 2, 4}, "bad value", "x = 1y");
  CHECK(std::string(e.what()) == "s.toml:2:4: error: bad value\n    x = 1y\n       ^");
  CHECK(e.message() == "bad value");
  CHECK(e.where().file == "s.toml");
  CHECK(e.where().line == 2);
  CHECK(e.where().column == 4);
}

TEST_CASE("edit_distance is the optimal string alignment distance") {
  CHECK(edit_distance("", "") == 0);
  CHECK(edit_distance("abc", "abc") == 0);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("abc", "") == 3);
  CHECK(edit_distance("kitten", "sitting") == 3);
  CHECK(edit_distance("sitting", "kitten") == 3);
  CHECK(edit_distance("Md", "M_d") == 1);     // insertion
  CHECK(edit_distance("M_d", "Md") == 1);     // deletion
  CHECK(edit_distance("kv", "kp") == 1);      // substitution
  CHECK(edit_distance("flaw", "lawn") == 2);
  CHECK(edit_distance("ab", "ba") == 1);      // a transposition of neighbours
  CHECK(edit_distance("sni", "sin") == 1);    // so 'sni' suggests 'sin', not 'sec' (2)
  CHECK(edit_distance("sni", "sec") == 2);
  CHECK(edit_distance("ca", "abc") == 3);     // no edit of a transposed pair again
}

TEST_CASE("a long line is shown as the part around the column, the caret still under it") {
  const std::string line = std::string(1000, 'a') + "X" + std::string(1000, 'b');
  const std::string d = format_diagnostic({"a.toml", 1, 1001}, "m", line);
  const auto excerpt = d.substr(d.find('\n') + 1, d.rfind('\n') - d.find('\n') - 1);
  const auto caret = d.substr(d.rfind('\n') + 1);
  CHECK(excerpt == "    ..." + std::string(80, 'a') + "X" + std::string(79, 'b') + "...");
  CHECK(caret == "    " + std::string(83, ' ') + "^");
  // At the start: no leading dots.
  const std::string start = format_diagnostic({"a.toml", 1, 1}, "m", line);
  CHECK(start == "a.toml:1:1: error: m\n    " + std::string(160, 'a') + "...\n    ^");
  // The cut does not split a UTF-8 character.
  // (the window would start at byte 101, the second byte of the character)
  const std::string wide = std::string(100, 'a') + "\xc5\xae" + std::string(300, 'b');
  const std::string w = format_diagnostic({"a.toml", 1, 182}, "m", wide);
  CHECK(w.find("    ...\xc5\xae" + std::string(79, 'b')) != std::string::npos);
}
