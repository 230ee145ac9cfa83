// The one JSON entry point (core/json_input.hpp) and the message escaping
// (core/printable.hpp): regression tests of issue 11's hostile inputs.
#include <catch2/catch.hpp>

#include <chrono>
#include <string>

#include "core/json_input.hpp"
#include "core/limits.hpp"
#include "core/printable.hpp"

using namespace duet;

namespace {

std::string error_of(const std::string& text, const std::string& what = "in.json") {
  try {
    (void)parse_json(text, what);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One line, no control byte, valid UTF-8, no nlohmann exception text.
void check_clean(const std::string& message) {
  INFO(message);
  CHECK(!message.empty());
  CHECK(message.find("json.exception") == std::string::npos);
  CHECK(is_valid_utf8(message));
  CHECK(escape_bytes(message) == message);
}

}  // namespace

TEST_CASE("parse_json: nesting is limited and the parse stops at the limit", "[model][json]") {
  const auto nest = [](std::size_t levels) {
    return std::string(levels, '[') + std::string(levels, ']');
  };
  CHECK_NOTHROW(parse_json(nest(limits::kMaxJsonDepth), "x"));
  const std::string e65 = error_of(nest(limits::kMaxJsonDepth + 1));
  CHECK(e65.find("nested deeper than 64 levels") != std::string::npos);
  check_clean(e65);

  // Issue 11: 10 000 levels inside an unknown key overflowed the stack; 1 000 000 levels gave
  // no answer in 30 s. The parse must stop at level 65, not read the rest.
  const std::string deep = "{\"x\": " + std::string(1000000, '[');
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = error_of(deep);
  CHECK(seconds_since(t0) < 0.5);
  CHECK(e.rfind("in.json: x[0][0][0]", 0) == 0);
  CHECK(e.find("nested deeper than 64 levels") != std::string::npos);
  CHECK(e.size() < 400);
  check_clean(e);
}

TEST_CASE("parse_json: a repeated key is an error naming the key and the object", "[model][json]") {
  CHECK(error_of(R"({"a": 1, "a": 2})") == "in.json: duplicate key \"a\" at the top level");
  CHECK(error_of(R"({"t": [{"id": 1}, {"id": 2, "x": 0, "id": 3}]})") ==
        "in.json: t[1]: duplicate key \"id\"");
  CHECK(error_of(R"({"a": {"b": {"c": 1}}, "d": {"c": 1, "c": 1}})") ==
        "in.json: d: duplicate key \"c\"");
  // The same key in different objects is fine.
  CHECK_NOTHROW(parse_json(R"({"a": {"k": 1}, "b": {"k": 1}, "k": [{"k": 2}]})", ""));
}

TEST_CASE("parse_json: numbers out of range and syntax errors in one clean line", "[model][json]") {
  // Issue 11: a raw "[json.exception.out_of_range.406]" for 1e999.
  const std::string big = error_of(R"({"A": [1e999], "B": [1]})", "p.json");
  CHECK(big == "p.json: A[0]: number 1e999 is out of range (line 1, column 13)");
  CHECK(error_of(R"({"A": [1, {"x": -1.8e308}]})").rfind("in.json: A[1].x: number -1.8e308", 0) ==
        0);
  const std::string syntax = error_of("{\"a\": [1,\n 2");
  CHECK(syntax.rfind("in.json: malformed JSON at line 2, column 3 (in a): ", 0) == 0);
  check_clean(syntax);
  check_clean(error_of(""));
  check_clean(error_of("{\"a\": 1} x"));
  // nlohmann echoes the last token: a control byte or a huge token is escaped and cut.
  const std::string token = error_of("{\"a\": \"" + std::string(100000, 'x') + "\x01");
  CHECK(token.size() < 400);
  check_clean(token);
  // Values come through unchanged.
  const auto j = parse_json(R"({"i": -3, "u": 18446744073709551615, "f": 0.5, "s": "é",
                                "n": null, "b": true, "a": [], "o": {}})",
                            "");
  CHECK(j["i"].get<int>() == -3);
  CHECK(j["u"].is_number_unsigned());
  CHECK(j["f"].get<double>() == 0.5);
  CHECK(j["s"] == "é");
  CHECK(j["n"].is_null());
  CHECK(j["a"].is_array());
  CHECK(j["o"].is_object());
  CHECK(j.dump() == nlohmann::json::parse(j.dump()).dump());
}

TEST_CASE("parse_json is as fast as nlohmann's parser on a large instance", "[model][json]") {
  std::string text = "{\"name\": \"big\", \"tasks\": [";
  for (int t = 0; t < 3000; ++t) {
    if (t) text += ',';
    text += "{\"id\": ";
    text += std::to_string(t);
    text += ", \"x\": 12.5, \"y\": -40.25, \"work\": 1.5, \"arms\": [\"A\", \"B\"]}";
  }
  text += "]}";
  const auto t0 = std::chrono::steady_clock::now();
  const auto j = parse_json(text, "big.json");
  const double ours = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const auto reference = nlohmann::json::parse(text);
  const double theirs = seconds_since(t1);
  CHECK(j == reference);
  CHECK(ours < 0.2);
  CHECK(ours < 3.0 * theirs + 0.01);
}

TEST_CASE("printable: control bytes and invalid UTF-8 escaped, long text cut", "[model][json]") {
  CHECK(escape_bytes("a\rb\x0b"
                     "c\x1c"
                     "d\ne\x7f") == "a\\x0db\\x0bc\\x1cd\\x0ae\\x7f");
  CHECK(escape_bytes("caf\xc3\xa9 \xe2\x82\xac") == "caf\xc3\xa9 \xe2\x82\xac");  // é €
  CHECK(escape_bytes("bad \xff\xfe end") == "bad \\xff\\xfe end");
  CHECK(escape_bytes("\xc3") == "\\xc3");                    // truncated sequence
  CHECK(escape_bytes("\xc0\xaf") == "\\xc0\\xaf");           // overlong '/'
  CHECK(escape_bytes("\xed\xa0\x80") == "\\xed\\xa0\\x80");  // a surrogate
  CHECK(escape_bytes("\xc2\x9b[2J") == "\\xc2\\x9b[2J");     // C1 CSI
  CHECK(is_valid_utf8("plain é"));
  CHECK(!is_valid_utf8("\xff"));

  const std::string huge(1 << 20, 'k');
  const std::string cut = message_line("tasks[0]." + huge + ": unknown field");
  CHECK(cut.size() < 400);
  CHECK(cut.find("... (1048600 bytes)") != std::string::npos);
  CHECK(printable("short") == "short");
  // Never cuts inside an escape or a multi-byte character.
  const std::string mixed = printable(std::string(200, '\x01'), 10);
  CHECK(mixed.rfind("\\x01\\x01...", 0) == 0);
  CHECK(is_valid_utf8(printable(std::string(100, '\xc3') + "\xa9", 7)));
}
