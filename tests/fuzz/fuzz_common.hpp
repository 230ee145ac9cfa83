#pragma once
// What the fuzz targets count as a finding (README, "Fuzzing"): the parsers may reject an input
// only with an InputError (core/errors.hpp) whose message is one printable line of sane
// length; any other exception, a sanitizer report, a timeout or a huge allocation is a bug.
// The per-input checks (tests/fuzz/fuzz_checks.hpp) throw a Finding; the libFuzzer main
// (fuzz_main.cpp) prints it and aborts, so libFuzzer keeps the input as crash-*, and the replay
// test (tests/fuzz_replay/) reports it as a failure naming the corpus file.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <string_view>
#include <typeinfo>
#include <utility>
#include <vector>

#include "core/errors.hpp"

namespace duet::fuzz {

// Longest message an error may carry: the issue asks for echoed input cut to a sane length.
inline constexpr std::size_t kMaxMessage = 1000;

// A finding listed in DUET_FUZZ_KNOWN (substrings separated by '|', e.g.
// "out_of_range.406|type_error.316"): skipped, to survey for other findings while a known one
// awaits its fix. Thrown by finding(), caught by run().
struct Known {};

// A finding: what is wrong, as one line (control bytes as \xNN, cut at 400 bytes). Not a
// std::exception, so that no handler of the code under test can take it for its own error.
struct Finding {
  std::string what;
};

inline bool is_known(const std::string& what) {
  const char* env = std::getenv("DUET_FUZZ_KNOWN");
  if (!env || !*env) return false;
  const std::string known = env;
  for (std::size_t b = 0; b <= known.size();) {
    const std::size_t e = std::min(known.find('|', b), known.size());
    if (e > b && what.find(known.substr(b, e - b)) != std::string::npos) return true;
    b = e + 1;
  }
  return false;
}

[[noreturn]] inline void finding(const std::string& what) {
  if (is_known(what)) throw Known{};
  std::string shown;
  for (const char c : what.substr(0, 400)) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      shown += hex;
    } else {
      shown += c;
    }
  }
  throw Finding{shown};
}

// The body of every check: returns 0 (libFuzzer's "keep going") unless a Finding is thrown.
template <class F>
int run(F&& f) {
  try {
    f();
  } catch (const Known&) {
  }
  return 0;
}

// DUET_FUZZ_MESSAGES=0 turns the message checks off, to look for deeper findings while the
// message fixes are pending.
inline bool check_messages() {
  static const bool on = [] {
    const char* v = std::getenv("DUET_FUZZ_MESSAGES");
    return !(v && std::string(v) == "0");
  }();
  return on;
}

// A message a user sees (an error, a rejected cache file's reason): one printable line of at
// most kMaxMessage bytes.
inline void check_message_text(const std::string& m) {
  if (!check_messages()) return;
  if (m.size() > kMaxMessage)
    finding("error message of " + std::to_string(m.size()) + " bytes: " + m.substr(0, 200));
  for (const char c : m) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f)
      finding("error message with control byte " + std::to_string(u) + ": " + m);
  }
}

inline void check_message(const InputError& e) {
  check_message_text(e.what());
  if (check_messages() && e.field().empty())
    finding(std::string("error message names no field: ") + e.what());
}

// Runs `f`. Known and Finding pass through; with `inputs_may_fail` an InputError is an expected
// rejection (its message checked), and every other exception is a finding named by `what`.
template <class F>
void run_guarded(const char* what, bool inputs_may_fail, F&& f) {
  try {
    f();
  } catch (const Known&) {
    throw;
  } catch (const Finding&) {
    throw;
  } catch (const std::exception& e) {
    const auto* input = dynamic_cast<const InputError*>(&e);
    if (input && inputs_may_fail)
      check_message(*input);
    else
      finding(std::string(what) + ": " + typeid(e).name() + ": " + e.what());
  } catch (...) {
    finding(std::string(what) + ": non-std exception");
  }
}

// Runs `f` on untrusted input: an InputError is an expected rejection, anything else a finding.
template <class F>
void expect_input_errors(F&& f) {
  run_guarded("unexpected", true, std::forward<F>(f));
}

// Runs `f` on data an accepted input produced: every exception is a finding.
template <class F>
void expect_no_error(const char* what, F&& f) {
  run_guarded(what, false, std::forward<F>(f));
}

// Whether some JSON object in `text` (valid JSON) repeats a key: a parser that accepts such a
// file silently keeps one of the values (the issue asks for duplicates to be rejected).
inline bool has_duplicate_keys(std::string_view text) {
  std::vector<std::set<std::string>> open;
  bool duplicate = false;
  using Event = nlohmann::json::parse_event_t;
  // (g++ does not take a (void) cast for the parser's warn_unused_result.)
  [[maybe_unused]] const auto whole = nlohmann::json::parse(
      text,
      [&](int, Event event, nlohmann::json& parsed) {
        if (event == Event::object_start) open.emplace_back();
        if (event == Event::object_end && !open.empty()) open.pop_back();
        if (event == Event::key && !open.empty() &&
            !open.back().insert(parsed.get<std::string>()).second)
          duplicate = true;
        return true;
      },
      false);
  return duplicate;
}

// An accepted JSON input must not repeat a key.
inline void check_no_duplicate_keys(std::string_view text) {
  if (has_duplicate_keys(text)) finding("accepted a JSON input with a duplicate key");
}

}  // namespace duet::fuzz
