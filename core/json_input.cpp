#include "core/json_input.hpp"

#include <algorithm>
#include <vector>

#include "core/limits.hpp"
#include "core/printable.hpp"

namespace duet {
namespace {

using nlohmann::json;

bool plain_key(const std::string& key) {
  return !key.empty() && key.size() <= 40 && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// Builds the document like nlohmann's own DOM parser, and checks depth and keys on the way.
// Not a json_sax subclass: sax_parse takes any type with these members, without virtual calls.
class CheckedBuilder {
 public:
  using number_integer_t = json::number_integer_t;
  using number_unsigned_t = json::number_unsigned_t;
  using number_float_t = json::number_float_t;
  using string_t = json::string_t;
  using binary_t = json::binary_t;

  explicit CheckedBuilder(std::string_view text) : text_(text) {}

  bool null() { return put(nullptr); }
  bool boolean(bool v) { return put(v); }
  bool number_integer(number_integer_t v) { return put(v); }
  bool number_unsigned(number_unsigned_t v) { return put(v); }
  bool number_float(number_float_t v, const string_t&) { return put(v); }
  bool string(string_t& v) { return put(std::move(v)); }
  bool binary(binary_t&) { return fail(path(Inner::Next), "binary values are not JSON text"); }
  bool start_object(std::size_t) { return open(json::value_t::object); }
  bool start_array(std::size_t) { return open(json::value_t::array); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(string_t& k) {
    Frame& f = stack_.back();
    if (f.node->contains(k)) {
      const std::string where = path(Inner::Last, stack_.size() - 1);
      return fail(where, "duplicate key \"" + printable(k, 40) + "\"" +
                             (where.empty() ? " at the top level" : ""));
    }
    f.slot = &(*f.node)[k];
    f.key = std::move(k);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) {
    const std::string at = location(position);
    if (ex.id == 406)  // number overflow: the only out_of_range the parser reports
      return fail(path(Inner::Next),
                  "number " + printable(last_token, 40) + " is out of range (" + at + ")");
    // Inside an array, whether the next element or the end was expected is not known here.
    const std::string where = path(Inner::Omit);
    // nlohmann's text without its "[json.exception.parse_error.101] parse error at line 1,
    // column 5: " prefix: the position is given in our own words, with the JSON path.
    std::string detail = ex.what();
    if (const auto p = detail.find("] "); p != std::string::npos) detail.erase(0, p + 2);
    if (detail.rfind("parse error", 0) == 0)
      if (const auto p = detail.find(": "); p != std::string::npos) detail.erase(0, p + 2);
    return fail("", "malformed JSON at " + at + (where.empty() ? "" : " (in " + where + ")") +
                        ": " + printable(detail, 160));
  }

  json& root() { return root_; }
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  struct Frame {
    json* node = nullptr;  // the array or object being filled
    json* slot = nullptr;  // objects: the value of the last key read
    std::string key;       // objects: the last key read, for messages
  };

  // Where the next value goes.
  json* place() {
    if (stack_.empty()) return &root_;
    Frame& f = stack_.back();
    if (f.node->is_array()) {
      f.node->emplace_back();
      return &f.node->back();
    }
    return f.slot;
  }

  template <class V>
  bool put(V&& v) {
    *place() = std::forward<V>(v);
    return true;
  }

  bool open(json::value_t type) {
    if (stack_.size() >= static_cast<std::size_t>(limits::kMaxJsonDepth))
      return fail(printable(path(Inner::Next), 120), "nested deeper than " +
                                                         std::to_string(limits::kMaxJsonDepth) +
                                                         " levels (the limit for JSON input)");
    json* node = place();
    *node = json(type);
    stack_.push_back({node, nullptr, {}});
    return true;
  }

  bool close() {
    stack_.pop_back();
    return true;
  }

  // How the innermost array of a path is shown: its next element (the value being read,
  // not placed yet), its last one, or no element.
  enum class Inner { Next, Last, Omit };

  // The JSON path of the value being read, over the first `frames` levels.
  [[nodiscard]] std::string path(Inner inner, std::size_t frames) const {
    std::string out;
    for (std::size_t k = 0; k < frames && out.size() < 200; ++k) {
      const Frame& f = stack_[k];
      if (f.node->is_array()) {
        const std::size_t size = f.node->size();
        const bool innermost = k + 1 == frames;
        if (innermost && inner == Inner::Omit) break;
        const bool next = innermost && inner == Inner::Next;
        if (!next && size == 0) break;
        // Appended piece by piece: "[" + to_string(...) trips GCC 12's -Wrestrict.
        out += '[';
        out += std::to_string(next ? size : size - 1);
        out += ']';
      } else {
        if (!f.slot) break;  // an object before its first key
        if (plain_key(f.key)) {
          if (!out.empty()) out += '.';
          out += f.key;
        } else {
          out += "[\"";
          out += printable(f.key, 40);
          out += "\"]";
        }
      }
    }
    return out;
  }
  [[nodiscard]] std::string path(Inner inner) const { return path(inner, stack_.size()); }

  [[nodiscard]] std::string location(std::size_t position) const {
    const std::size_t end = std::min(position, text_.size());
    std::size_t line = 1, line_start = 0;
    for (std::size_t k = 0; k < end; ++k)
      if (text_[k] == '\n') {
        ++line;
        line_start = k + 1;
      }
    return "line " + std::to_string(line) + ", column " + std::to_string(end - line_start + 1);
  }

  bool fail(const std::string& where, const std::string& reason) {
    if (error_.empty()) error_ = where.empty() ? reason : where + ": " + reason;
    return false;
  }

  std::string_view text_;
  json root_;
  std::vector<Frame> stack_;
  std::string error_;
};

}  // namespace

json parse_json(std::string_view text, const std::string& what) {
  CheckedBuilder builder(text);
  bool ok = false;
  try {
    ok = json::sax_parse(text.begin(), text.end(), &builder);
  } catch (const json::exception& e) {  // not expected from sax_parse; kept to one line
    throw InputError(what.empty() ? "json" : what, "malformed JSON: " + printable(e.what(), 160));
  }
  if (!ok) {
    const std::string& reason = builder.error().empty() ? "malformed JSON" : builder.error();
    throw InputError(what.empty() ? reason : what + ": " + reason);
  }
  return std::move(builder.root());
}

}  // namespace duet
