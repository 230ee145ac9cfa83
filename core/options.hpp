#pragma once
// One options table per solver (after HiGHS): each *Options struct lists its fields once, in
// `table()`, with a name, a help text and a range. The table drives everything else: parsing
// a value from text (the CLI binds each entry to `--name-with-dashes`), validation with a
// one-line UsageError naming the option, the JSON "settings" block of plan files, and the
// log of the settings that differ from the defaults. Adding an option is one line in its
// struct's table().
#include <cstdint>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

namespace duet {

class OptionTable {
 public:
  // A choice between named values (an enum): read and written through its name.
  struct Choice {
    std::vector<std::string> names;
    std::function<std::string()> get;
    std::function<void(const std::string&)> set;  // called with one of `names`
  };
  using Field = std::variant<bool*, int*, long*, std::uint64_t*, double*, std::string*, Choice>;

  struct Entry {
    std::string name;  // snake_case: the JSON key; the CLI flag is --name with dashes
    std::string help;
    Field field = static_cast<bool*>(nullptr);
    double lo = -std::numeric_limits<double>::infinity();  // numbers: allowed range
    double hi = std::numeric_limits<double>::infinity();
    bool lo_open = false;   // lo itself is not allowed
    bool infinite = false;  // doubles: +infinity allowed ("no limit", written as null)
    std::string unit;       // shown in the help text ("s", "mm")
    [[nodiscard]] std::string flag() const;
    [[nodiscard]] std::string text() const;   // current value as the CLI would take it
    [[nodiscard]] std::string type() const;   // INT, UINT, FLOAT, TEXT, BOOL or {a,b,c}
    [[nodiscard]] std::string range() const;  // "in [2, 100000]", "> 0", or "" (any)
    void parse(const std::string& text);      // throws UsageError, leaving the field unchanged
    void check() const;                       // throws UsageError
    [[nodiscard]] nlohmann::json to_json() const;
    void from_json(const nlohmann::json& j);  // throws UsageError

   private:
    void store(const std::string& text);  // parses into the field, no range check
  };

  explicit OptionTable(std::string component) : component_(std::move(component)) {}

  OptionTable& flag(std::string name, bool& field, std::string help);
  OptionTable& integer(std::string name, int& field, std::string help, double lo, double hi);
  OptionTable& integer(std::string name, long& field, std::string help, double lo, double hi);
  OptionTable& integer(std::string name, std::uint64_t& field, std::string help);  // any value
  // A number in [lo, hi] (lo excluded with `lo_open`); `infinite`: +inf means "none".
  OptionTable& number(std::string name, double& field, std::string help, double lo, double hi,
                      bool lo_open = false, bool infinite = false, std::string unit = "");
  OptionTable& text(std::string name, std::string& field, std::string help);
  OptionTable& choice(std::string name, Choice choice, std::string help);

  [[nodiscard]] const std::string& component() const { return component_; }
  [[nodiscard]] std::vector<Entry>& entries() { return entries_; }
  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }

  void validate() const;  // every entry in range; throws UsageError naming the option
  [[nodiscard]] nlohmann::json to_json() const;
  // Sets the entries a JSON object names; an unknown key is a UsageError.
  void from_json(const nlohmann::json& j);

 private:
  std::string component_;  // "ga", "memetic", ...: names the table in logs and JSON
  std::vector<Entry> entries_;
};

// What differs between two tables of the same options, as "--flag value (default d)" items.
std::vector<std::string> non_defaults(const OptionTable& now, const OptionTable& defaults);

// The table of a const options value: `table()` binds mutable fields, so work on a copy.
template <class Options>
void validate_options(const Options& o) {
  Options copy = o;
  copy.table().validate();
}
template <class Options>
nlohmann::json options_json(const Options& o) {
  Options copy = o;
  return copy.table().to_json();
}
template <class Options>
std::vector<std::string> options_non_defaults(const Options& o) {
  Options copy = o, defaults{};
  return non_defaults(copy.table(), defaults.table());
}

}  // namespace duet
