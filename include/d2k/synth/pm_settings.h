// The population manager's settings: every variable of the tutorial's pm tables (5.2, pm:
// general setup, logging, genetic operators, metrics and selection, #metric<N>) and the
// cfgFilters listed as #filter<N> contexts (pmComponent, cfgFilter). See docs/selection.md.
#pragma once

#include <string>
#include <vector>

#include "d2k/io/pfile.h"
#include "d2k/synth/metric_spec.h"

namespace d2k {

// largest popSize and initPopSize (bounds the memory a population may take)
constexpr int kMaxPopulationSize = 100000;  // popSize, initPopSize: the initial population is held whole (about 4 KB a design)

// rates of the genetic operators (probabilities per new design) and their switches
// how parents are drawn (pm `parentSelection`, a d2k addition, docs/selection.md)
enum class ParentSelection {
  Roulette,    // fitness-proportionate, Darwin2K's
  Tournament,  // the fittest of tournamentSize designs drawn uniformly
};

struct OperatorSettings {
  double cp_xover_rate = 0.1;       // cpXoverRate, commonality-preserving crossover
  double xover_rate = 0.7;          // xoverRate, subgraph crossover
  double param_xover_rate = 0.15;   // paramXoverRate, parameter crossover
  double param_mutation_rate = 0.02;  // paramMutationRate
  double att_mutation_rate = 0.01;  // attMutationRate, attachment mutation
  double replacement_rate = 0.01;   // replacementRate, module replacement
  double insertion_rate = 0.01;     // insertionRate, module insertion
  double deletion_rate = 0.01;      // deletionRate, module deletion
  double permutation_rate = 0.01;   // permuationRate (tutorial spelling) or permutationRate
  bool subgraph_fixing = true;      // doSubgraphFixing, with commonality-preserving crossover
  bool adaptive_mutation = false;   // useAdaptiveMutation
  double adaptive_mutation_time_constant = 5;  // adaptiveMutationTimeConstant, in units of popSize
  bool reuse_embryos = false;       // reuseEmbryos: embryos as parents after a refill

  // duplication rate: one minus the three crossover rates (read_pm_settings keeps it in [0, 1])
  double duplication_rate() const { return 1 - cp_xover_rate - xover_rate - param_xover_rate; }
};

// one cfgFilter: its own variables (dofFilter min/max, ...) are read from `context` by the filter
struct FilterSpec {
  std::string context;     // p-file context holding the filter's variables, e.g. "filter0"
  std::string class_name;  // `char class[]`, the cfgFilter class, e.g. "dofFilter"
  bool enabled = true;     // `int enabled`
  int verbose_level = 1;   // `int verboseLevel`, -1 (none) .. 4 (ultraspew)
};

struct PmSettings {
  // general setup
  bool read_population = false;              // readPopulation
  std::string pop_filename;                  // popFilename (resolved); "" when not given
  bool read_fitness = true;                  // readFitness
  bool reevaluate_population = false;        // reevaluatePopulation
  bool save_and_quit_after_creation = false; // saveAndQuitAfterCreation
  bool save_after_decimation = true;         // saveAfterDecimation
  int creation_timeout = 10000;              // designs, creationTimeout; default 10 * initPopSize
  int debug_limit = -1;                      // evaluations, debugLimit; <= 0: no limit
  int min_limit = 2000;                      // evaluations, minLimit; default max(2000, 20 * popSize)
  bool fill_at_start_of_group = true;        // fillAtStartOfGroup
  bool prevent_duplicates = true;            // preventDuplicates
  int pop_size = 100;                        // designs, popSize
  int init_pop_size = 1000;                  // designs, initPopSize
  int max_individuals = 60000;               // evaluations, maxIndividuals
  int stage_limit = 20000;                   // evaluations, stageLimit
  bool stop_at_max = false;                  // stopAtMax
  int num_task_params = 0;                   // numTaskParams
  int random_seed = -1;                      // randomSeed, the run's seed unless --seed is given; -1: not set
  std::string eval_type;                     // evalType, the evaluator class
  std::string eval_param_file;               // evalParamFile (resolved)
  std::string component_db_filename;         // componentDBFilename (resolved)
  std::string module_db_filename;            // moduleDBFilename (resolved)
  std::string kernel_filename;               // kernelFilename or embryoFilename (resolved)

  // logging and data collection
  bool log_population = true;      // logPopulation
  bool log_all_optimal_sets = false;  // logAllOptimalSets
  int optimal_log_interval = 100;  // evaluations, optimalLogInterval
  int log_interval = -1;           // evaluations, logInterval; <= 0: always pop.l

  OperatorSettings operators;  // genetic operators

  // metrics and selection
  SelectionMode selection_mode = SelectionMode::Req;  // selectionMode
  int req_start_group = 0;                            // reqStartGroup
  ParentSelection parent_selection = ParentSelection::Roulette;  // parentSelection (d2k)
  int tournament_size = 2;                            // tournamentSize (d2k), designs per tournament
  bool share_topologies = false;                      // shareTopologies (d2k)
  std::vector<MetricSpec> metrics;                    // #metric0 .. #metric<numMetrics-1>
  std::vector<FilterSpec> filters;                    // #filter0 .. #filter<numFilters-1>
};

// reads the pm settings from the global context, #metric<N> and #filter<N>. Relative file
// names are resolved against the folder of p.file().
// @throws InputError at the variable for a wrong type or unusable value, and naming the file for
//   a missing required one (rules in docs/selection.md)
PmSettings read_pm_settings(const PFile& p);
// the same, but with problems each group of settings, metric and filter that fails is kept
// there and reading goes on with the next; the settings are usable only when it stayed empty
PmSettings read_pm_settings(const PFile& p, std::vector<InputError>* problems);

}  // namespace d2k
