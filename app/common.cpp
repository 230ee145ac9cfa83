#include "app/common.hpp"

#include <iostream>

#include "core/printable.hpp"

namespace duet::app {

void add_options(CLI::App* sub, OptionTable table) {
  for (OptionTable::Entry& e : table.entries()) {
    if (auto* b = std::get_if<bool*>(&e.field)) {
      bool* field = *b;
      if (*field) {  // on by default: the flag turns it off
        const std::string off = "--no-" + e.flag().substr(2);
        sub->add_flag_callback(
            off, [field] { *field = false; }, "no " + e.help);
      } else {
        sub->add_flag_callback(
            e.flag(), [field] { *field = true; }, e.help);
      }
      continue;
    }
    std::string help = e.help + " (default " + (e.text().empty() ? "none" : e.text());
    if (!e.unit.empty()) help += " " + e.unit;
    if (!e.range().empty()) help += "; " + e.range();
    sub->add_option_function<std::string>(
           e.flag(), [e](const std::string& value) mutable { e.parse(value); }, help + ")")
        ->type_name(e.type());
  }
}

void print_json(const nlohmann::json& j) {
  // Strings from the input are valid UTF-8 by the time they get here; should one not be,
  // it is printed with U+FFFD in its place rather than throwing type_error.316.
  std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
}

void log_settings(const std::vector<std::string>& non_defaults) {
  if (non_defaults.empty()) return;
  std::cerr << "settings:";
  for (std::size_t k = 0; k < non_defaults.size(); ++k)
    std::cerr << (k ? ", " : " ") << non_defaults[k];
  std::cerr << "\n";
}

std::pair<int, int> parse_arm_pair(const Instance& instance, const std::string& text,
                                   const std::string& flag) {
  const auto comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
    throw UsageError(flag, "expected two arm names X,Y");
  std::string names;
  for (int a = 0; a < instance.num_arms(); ++a) names += (a ? ", " : "") + instance.arm_name(a);
  auto arm = [&](const std::string& name) {
    const int a = instance.arm_index(name);
    if (a < 0)
      throw UsageError(flag,
                       "no arm named '" + printable(name, 40) + "' (the cell has " + names + ")");
    return a;
  };
  const int x = arm(text.substr(0, comma)), y = arm(text.substr(comma + 1));
  if (x == y) throw UsageError(flag, "name two different arms");
  return {x, y};
}

}  // namespace duet::app
