#include "app/common.hpp"

#include <iostream>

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

}  // namespace duet::app
