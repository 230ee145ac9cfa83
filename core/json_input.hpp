#pragma once
// The one entry point for JSON a user gives duet (instances, plan files, timed-event
// problems): nlohmann's parser, driven through its SAX interface so that the input is
// checked while it is read:
//   - nesting deeper than limits::kMaxJsonDepth stops the parse at once (a million levels
//     fail as fast as 65);
//   - a key repeated in one object is an error (nlohmann would keep the last one);
//   - a number beyond a double's range (1e999) is an error naming where it is.
// Every failure is one line: "WHAT: [PATH: ]reason", PATH the JSON path ("tasks[3].x")
// where known, with no "[json.exception...]" text and the quoted input escaped and cut.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "core/errors.hpp"

namespace duet {

// `what` names the input in errors (a path, "instance"); empty: no prefix. Throws InputError.
[[nodiscard]] nlohmann::json parse_json(std::string_view text, const std::string& what);

// The same error thrown as Error (InstanceError, PlanError, TimedEventError).
template <class Error>
[[nodiscard]] nlohmann::json parse_json_as(std::string_view text, const std::string& what) {
  try {
    return parse_json(text, what);
  } catch (const Error&) {
    throw;
  } catch (const InputError& e) {
    throw Error(e.what());
  }
}

}  // namespace duet
