// What a finished synthesis run found, said so that a user can act on it: the verdict line,
// the table of the feasibly-optimal designs with each requirement's margin, the next commands,
// and the same facts as OUT/summary.json (docs/synthesis-runs.md).
#pragma once

#include <chrono>
#include <cstddef>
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

// the population index of the design the verdict names: the lightest feasible optimal design
// when the run is feasible, else the optimal design that comes closest; npos without designs
std::size_t verdict_member(const SynthSummary& s);

// OUT/summary.json: feasible, verdict, best (the verdict's design: file, birth, feasible, and
// each requirement it misses with value and margin), evaluations, first_feasible_evaluation,
// requirement_group, seconds, stop, search, seed, threads, d2k_version, pm_hash, date,
// requirements and designs (file, mjcf, feasible, metrics as `d2k eval --json` gives them)
std::string summary_json(const SynthSummary& s);

// "2026-12-21T18:02:11Z": the time in UTC, to the second
std::string utc_timestamp(std::chrono::system_clock::time_point t);

}  // namespace d2k
