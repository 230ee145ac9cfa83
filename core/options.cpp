#include "core/options.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/errors.hpp"
#include "core/printable.hpp"

namespace duet {
namespace {

std::string shortest(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

template <class T>
T parse_integer(const std::string& text, const std::string& flag) {
  T v{};
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw UsageError(flag, "expected a whole number, got '" + printable(text) + "'");
  return v;
}

std::string range_text(const OptionTable::Entry& e) {
  const bool is_int = !std::holds_alternative<double*>(e.field);
  auto bound = [&](double b) {
    return is_int && std::isfinite(b) ? std::to_string(static_cast<long long>(b)) : shortest(b);
  };
  if (std::isinf(e.hi)) return (e.lo_open ? "> " : ">= ") + bound(e.lo);
  return std::string("in ") + (e.lo_open ? "(" : "[") + bound(e.lo) + ", " + bound(e.hi) + "]";
}

OptionTable::Entry make_entry(std::string name, std::string help, OptionTable::Field field,
                              double lo = -std::numeric_limits<double>::infinity(),
                              double hi = std::numeric_limits<double>::infinity()) {
  OptionTable::Entry e;
  e.name = std::move(name);
  e.help = std::move(help);
  e.field = std::move(field);
  e.lo = lo;
  e.hi = hi;
  return e;
}

}  // namespace

std::string OptionTable::Entry::flag() const {
  std::string f = "--" + name;
  std::replace(f.begin(), f.end(), '_', '-');
  return f;
}

std::string OptionTable::Entry::text() const {
  return std::visit(
      [](const auto& p) -> std::string {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, bool*>)
          return *p ? "true" : "false";
        else if constexpr (std::is_same_v<P, double*>)
          return shortest(*p);
        else if constexpr (std::is_same_v<P, std::string*>)
          return *p;
        else if constexpr (std::is_same_v<P, Choice>)
          return p.get();
        else
          return std::to_string(*p);
      },
      field);
}

std::string OptionTable::Entry::type() const {
  return std::visit(
      [](const auto& p) -> std::string {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, bool*>)
          return "BOOL";
        else if constexpr (std::is_same_v<P, double*>)
          return "FLOAT";
        else if constexpr (std::is_same_v<P, std::string*>)
          return "TEXT";
        else if constexpr (std::is_same_v<P, std::uint64_t*>)
          return "UINT";
        else if constexpr (std::is_same_v<P, Choice>) {
          std::string all;
          for (const auto& n : p.names) all += (all.empty() ? "{" : ",") + n;
          return all + "}";
        } else
          return "INT";
      },
      field);
}

std::string OptionTable::Entry::range() const {
  const bool numeric = std::holds_alternative<double*>(field) ||
                       std::holds_alternative<int*>(field) || std::holds_alternative<long*>(field);
  if (!numeric || (std::isinf(lo) && std::isinf(hi))) return "";
  return range_text(*this);
}

void OptionTable::Entry::check() const {
  auto in_range = [&](double v) { return (lo_open ? v > lo : v >= lo) && v <= hi; };
  std::visit(
      [&](const auto& p) {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, double*>) {
          const double v = *p;
          if (std::isnan(v) || (std::isinf(v) && !(infinite && v > 0)))
            throw UsageError(flag(), "must be a finite number, got " + shortest(v));
          if (!(std::isinf(v) && infinite) && !in_range(v))
            throw UsageError(flag(), "must be " + range_text(*this) + ", got " + shortest(v));
        } else if constexpr (std::is_same_v<P, int*> || std::is_same_v<P, long*>) {
          if (!in_range(static_cast<double>(*p)))
            throw UsageError(flag(),
                             "must be " + range_text(*this) + ", got " + std::to_string(*p));
        } else if constexpr (std::is_same_v<P, Choice>) {
          const std::string v = p.get();
          if (std::find(p.names.begin(), p.names.end(), v) == p.names.end())
            throw UsageError(flag(), "unknown value '" + v + "'");
        }
      },
      field);
}

void OptionTable::Entry::parse(const std::string& value) {
  // A rejected value leaves the field as it was.
  const std::string before = text();
  store(value);
  try {
    check();
  } catch (const UsageError&) {
    store(before);
    throw;
  }
}

void OptionTable::Entry::store(const std::string& value) {
  std::visit(
      [&](auto& p) {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, bool*>) {
          if (value == "true" || value == "1")
            *p = true;
          else if (value == "false" || value == "0")
            *p = false;
          else
            throw UsageError(flag(), "expected true or false, got '" + printable(value) + "'");
        } else if constexpr (std::is_same_v<P, double*>) {
          double v = 0;
          const auto r = std::from_chars(value.data(), value.data() + value.size(), v);
          if (value.empty() || r.ec != std::errc() || r.ptr != value.data() + value.size())
            throw UsageError(flag(), "expected a number, got '" + printable(value) + "'");
          *p = v;
        } else if constexpr (std::is_same_v<P, std::string*>) {
          *p = value;
        } else if constexpr (std::is_same_v<P, Choice>) {
          if (std::find(p.names.begin(), p.names.end(), value) == p.names.end()) {
            std::string all;
            for (const auto& n : p.names) all += (all.empty() ? "" : ", ") + n;
            throw UsageError(
                flag(), "unknown value '" + printable(value) + "' (expected one of " + all + ")");
          }
          p.set(value);
        } else {
          *p = parse_integer<std::remove_pointer_t<P>>(value, flag());
        }
      },
      field);
}

nlohmann::json OptionTable::Entry::to_json() const {
  return std::visit(
      [](const auto& p) -> nlohmann::json {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, Choice>)
          return p.get();
        else if constexpr (std::is_same_v<P, double*>)
          return std::isfinite(*p) ? nlohmann::json(*p) : nlohmann::json(nullptr);
        else
          return *p;
      },
      field);
}

void OptionTable::Entry::from_json(const nlohmann::json& j) {
  if (j.is_null() && std::holds_alternative<double*>(field) && infinite) {
    *std::get<double*>(field) = std::numeric_limits<double>::infinity();
    return;
  }
  if (j.is_string()) return parse(j.get<std::string>());
  if (j.is_boolean() && std::holds_alternative<bool*>(field)) {
    *std::get<bool*>(field) = j.get<bool>();
    return;
  }
  if (j.is_number()) return parse(j.dump());
  throw UsageError(flag(), "unexpected JSON value " + printable(j.dump(), 40));
}

OptionTable& OptionTable::flag(std::string name, bool& field, std::string help) {
  entries_.push_back(make_entry(std::move(name), std::move(help), &field));
  return *this;
}
OptionTable& OptionTable::integer(std::string name, int& field, std::string help, double lo,
                                  double hi) {
  entries_.push_back(make_entry(std::move(name), std::move(help), &field, lo, hi));
  return *this;
}
OptionTable& OptionTable::integer(std::string name, long& field, std::string help, double lo,
                                  double hi) {
  entries_.push_back(make_entry(std::move(name), std::move(help), &field, lo, hi));
  return *this;
}
OptionTable& OptionTable::integer(std::string name, std::uint64_t& field, std::string help) {
  entries_.push_back(make_entry(std::move(name), std::move(help), &field));
  return *this;
}
OptionTable& OptionTable::number(std::string name, double& field, std::string help, double lo,
                                 double hi, bool lo_open, bool infinite, std::string unit) {
  Entry e = make_entry(std::move(name), std::move(help), &field, lo, hi);
  e.lo_open = lo_open;
  e.infinite = infinite;
  e.unit = std::move(unit);
  entries_.push_back(std::move(e));
  return *this;
}
OptionTable& OptionTable::text(std::string name, std::string& field, std::string help) {
  entries_.push_back(make_entry(std::move(name), std::move(help), &field));
  return *this;
}
OptionTable& OptionTable::choice(std::string name, Choice choice, std::string help) {
  entries_.push_back(make_entry(std::move(name), std::move(help), std::move(choice)));
  return *this;
}

void OptionTable::validate() const {
  for (const Entry& e : entries_) e.check();
}

nlohmann::json OptionTable::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const Entry& e : entries_) j[e.name] = e.to_json();
  return j;
}

void OptionTable::from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw UsageError(component_, "expected a JSON object of options");
  for (const auto& [key, value] : j.items()) {
    auto it = std::find_if(entries_.begin(), entries_.end(),
                           [&wanted = key](const Entry& e) { return e.name == wanted; });
    if (it == entries_.end())
      throw UsageError(component_ + "." + printable(key, 60), "unknown option");
    it->from_json(value);
  }
}

std::vector<std::string> non_defaults(const OptionTable& now, const OptionTable& defaults) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < now.entries().size() && k < defaults.entries().size(); ++k) {
    const auto& e = now.entries()[k];
    const std::string d = defaults.entries()[k].text();
    if (e.text() != d) out.push_back(e.flag() + " " + e.text() + " (default " + d + ")");
  }
  return out;
}

}  // namespace duet
