#pragma once
// The magnitudes every input format accepts (papers/formats.md, "Limits"). They are far
// beyond any real cell and chosen to fit together: every move of a valid instance lasts at
// most 2 * 360 deg / kMinSpeed = 7.2e5 s (or 2 * sqrt(360 deg / kMinAccel) = 1.2e3 s), every
// work at most kMaxWork, so every operation at most kMaxDuration, and a schedule of at most
// kMaxTasks tasks per arm (2 * kMaxTasks + 1 operations, plus waits for the other arm)
// ends well before kMaxPlanTime. So a plan duet writes is always one duet reads back, and
// no sum of times overflows or loses all precision.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace duet::limits {

// JSON (instances, plan files, timed-event problems): nesting levels of arrays and objects.
inline constexpr int kMaxJsonDepth = 64;

// Instances.
inline constexpr double kMaxCoordinate = 1e6;  // mm: |x|, |y| of bases, homes and tasks
inline constexpr double kMinLength = 1e-3;     // mm: link lengths and radii
inline constexpr double kMaxLength = 1e6;      // mm: link lengths, radii, safety margin
inline constexpr double kMaxJointDeg = 720.0;  // deg: |joint limit|, |home joint angle|
inline constexpr double kMinSpeed = 1e-3;      // deg/s: joint speed limits
inline constexpr double kMaxSpeed = 1e6;
inline constexpr double kMinAccel = 1e-3;  // deg/s^2: joint acceleration limits
inline constexpr double kMaxAccel = 1e6;
inline constexpr double kMaxWork = 1e7;  // s: a task's work time
// Tasks in an instance: each arm's travel-time matrix has (tasks + 1)^2 entries, 200 MB at
// this limit, allocated when the instance is made.
inline constexpr int kMaxTasks = 5000;
// Task ids are 32-bit signed integers.
inline constexpr std::int64_t kMinTaskId = INT32_MIN;
inline constexpr std::int64_t kMaxTaskId = INT32_MAX;

// Timed-event problems: every duration in [0, kMaxDuration], and at most kMaxTimedEventCells
// pairs (i, j), 0 <= i <= n, 0 <= j <= m, of A's and B's operation or point indices: the
// conflict mask takes one byte a pair, the exact method up to about 125 bytes a pair it reaches.
inline constexpr double kMaxDuration = 1e7;  // s
inline constexpr long long kMaxTimedEventCells = 10'000'000;
// K-chain timed-event problems (model/multi_chain.hpp): 2 to kMaxChains chains, and every pair
// of chains within the two-chain size limit above.
inline constexpr int kMaxChains = 16;

// Plan files: start, end and makespan in [0, kMaxPlanTime].
inline constexpr double kMaxPlanTime = 1e12;  // s

// TSPLIB files.
inline constexpr long kMaxTsplibDimension = 10001;   // nodes, the depot included
inline constexpr double kMaxTsplibCoordinate = 1e9;  // |x|, |y|

// A limit as messages and docs write it: 0.001, 1e6, 1e-3 (no "1e+06").
inline std::string text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);  // 1e+06, 0.001, 720
  if (std::strtod(buf, nullptr) != v) std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (const auto e = s.find('e'); e != std::string::npos) {
    std::string exp = s.substr(e + 1);
    const bool negative = exp[0] == '-';
    exp.erase(0, exp[0] == '-' || exp[0] == '+' ? 1 : 0);
    exp.erase(0, std::min(exp.find_first_not_of('0'), exp.size() - 1));
    s = s.substr(0, e + 1) + (negative ? "-" : "") + exp;
  }
  return s;
}

}  // namespace duet::limits
