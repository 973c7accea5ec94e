// The one place where a solver family's fallback chain runs (every family's entry point uses it):
// the chosen back-end first, then the fallbacks declared with it in register_*.cpp (attached by
// Registry::create_with_fallbacks), until one result is accepted; the summary of the result then
// records the fallback (fallback_from = the chosen back-end, message = "fallback after <why the
// earlier ones were passed over>; <the taker's own message>").
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

#include "core/solve_status.hpp"

namespace omtscan::solver_detail {

/// One back-end's try: its result, why it is passed over ("" = accepted), and whether the chain
/// stops there (no fallback can do better, e.g. an invalid problem).
template <class Result>
struct ChainAttempt {
  Result result;
  std::string why;
  bool stop = false;
};

template <class Result>
struct ChainOutcome {
  Result result;          // the accepted one, else the last one tried
  std::size_t taken = 0;  // its position in the chain (0 = the chosen back-end)
  bool accepted = false;  // whether any result was accepted
  std::string notes;      // why the back-ends before `taken` were passed over, "; "-separated
};

/// Runs try_one(0), try_one(1), ... try_one(n - 1) (each returning a ChainAttempt<Result>) until
/// one is accepted or one says stop. n >= 1.
template <class Result, class TryOne>
ChainOutcome<Result> run_fallback_chain(std::size_t n, TryOne&& try_one) {
  ChainOutcome<Result> out;
  for (std::size_t k = 0; k < n; ++k) {
    ChainAttempt<Result> a = try_one(k);
    out.result = std::move(a.result);
    out.taken = k;
    if (a.why.empty()) {
      out.accepted = true;
      return out;
    }
    out.notes += (out.notes.empty() ? "" : "; ") + a.why;
    if (a.stop) break;
  }
  return out;
}

/// Marks `summary` as the result of a fallback from `chosen`, for the reasons in `notes`.
inline void record_fallback(SolveSummary& summary, std::string_view chosen,
                            const std::string& notes) {
  summary.fallback_from = std::string(chosen);
  summary.message =
      "fallback after " + notes + (summary.message.empty() ? "" : "; " + summary.message);
}

/// The common case (assigners, sequencers, dispatchers): attempt k is `run(k)`, judged by
/// `reject(result)` ("" = accepted). A result taken after a fallback, or the last one when none
/// was accepted, records the fallback in its summary.
template <class Result, class Run, class Reject>
Result solve_with_fallbacks(std::size_t n, std::string_view chosen, Run&& run, Reject&& reject) {
  ChainOutcome<Result> out = run_fallback_chain<Result>(n, [&](std::size_t k) {
    ChainAttempt<Result> a;
    a.result = run(k);
    a.why = reject(a.result);
    return a;
  });
  if (out.taken > 0) record_fallback(out.result.summary, chosen, out.notes);
  return std::move(out.result);
}

}  // namespace omtscan::solver_detail
