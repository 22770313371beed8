// What a finished synthesis run found, said so that a user can act on it: the verdict line,
// the table of the feasibly-optimal designs with each requirement's margin, the next commands,
// and the same facts as OUT/summary.json (docs/synthesis-runs.md).
#pragma once

#include <string>

#include "d2k/synth/synthesizer.h"

namespace d2k {

// "feasible: 3 designs meet every requirement; lightest 24.1 kg" or "not feasible: the best
// design fails actuatorSaturationMetric MAX 1.34 <= 1 (group 1); try --budget 2400 or another seed"
std::string run_verdict(const SynthSummary& s);

// the feasibly-optimal designs, one row each: a column per pm metric (name, mode, unit; the
// requirement under it), the margin of every requirement (positive: met by that much), the
// design's files
std::string optimal_table(const SynthSummary& s);

// OUT/summary.json: feasible, evaluations, first_feasible_evaluation, requirement_group,
// seconds, stop, search, seed, metrics (the pm's requirements) and designs (file, mjcf,
// feasible, metrics as `d2k eval --json` gives them)
std::string summary_json(const SynthSummary& s);

}  // namespace d2k
