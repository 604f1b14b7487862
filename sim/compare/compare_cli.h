// Body of the `rg1 compare A.png B.png [--diff PNG] [--threshold N] [--json]` subcommand. The
// argument parsing lives in the rg1 frontend (sim/cli); this is everything after it.
#pragma once

#include <optional>
#include <ostream>
#include <string>

namespace rg1 {

// Reads reference `a_path` and test image `b_path`, compares them (compare() in metrics.h,
// default edge threshold), optionally writes the diff heat map (diff_heat_map(), red = the
// largest error) to `diff_out`, and prints to `out` either a readable table or, with `json`, one
// JSON object: to_json() plus "reference", "test", "diff_map" (path or null) and
// "diff_full_scale".
//
// Returns 0 when the comparison was made, whether or not the images differ (the numbers are
// the answer; a caller wanting a pass/fail verdict applies its own bound to them). Returns 1 on
// any error (unreadable or invalid PNG, size mismatch, threshold outside 0..255, diff map not
// writable), after printing one message naming the file and the problem to `out`: a line
// starting "rg1 compare: error: ", or with `json` an object {"error": "..."}, so that `out`
// stays valid JSON for a script.
int compare_main(const std::string& a_path, const std::string& b_path,
                 const std::optional<std::string>& diff_out, int threshold, std::ostream& out,
                 bool json = false);

}  // namespace rg1
