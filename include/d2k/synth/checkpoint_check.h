// A checkpoint against the run it claims to continue: parse_checkpoint checks the format, this
// checks that the state fits the pm settings of the run, whole, before a resume changes
// anything, so that a damaged or edited checkpoint cannot crash the GA or write designs that
// `d2k check` rejects.
#pragma once

#include <string>

#include "d2k/synth/checkpoint.h"
#include "d2k/synth/pm_settings.h"

namespace d2k {

// the requirement group is one of the pm's, the tracker counts every evaluation, every design
// has one value per metric, a birth below nextBirth and passes check_design; the population
// is within the run's sizes and not empty past the initial phase; pending designs only in the
// initial phase of a run with readPopulation, and with it no more designs in population and
// pending together than read_designs, the designs popFilename holds
// @throws InputError naming file#/json/pointer (or the configuration's line and column)
void check_checkpoint_fits(const Checkpoint& c, const PmSettings& s, const std::string& file, size_t read_designs = 0);

}  // namespace d2k
