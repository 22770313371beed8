// memory of a long run (tests/synth/synth_memory_test.cc, tools/bench_memory): the synth_run pm
// with no evaluation limit of its own (--budget decides) on eval.p, the synth_run task cut to
// 0.05 s (5 steps), so that a run is mostly creating, compiling and logging designs
int readPopulation = 0;
int numTaskParams = 0;
char evalType[] = "pathEvaluator";
char evalParamFile[] = "eval.p";
char componentDBFilename[] = "../../../components/d2k.db";
char moduleDBFilename[] = "../../../tasks/arm_path/moduleDB.l";
char kernelFilename[] = "../../../tasks/arm_path/kernel.l";

int popSize = 16;
int initPopSize = 48;
int maxIndividuals = 6000;
int stageLimit = 100;
int minLimit = 40;
int debugLimit = 0;
// no operator that grows a design (insertions, subgraph crossovers): designs stay the size
// the kernels and the initial insertions make, so memory tells evaluations, not bloat, apart
double insertionRate = 0;
double xoverRate = 0;
double cpXoverRate = 0;

int numFilters = 2;
int numMetrics = 3;
enum selectionMode = req;

#filter0
char class[] = "dofFilter";
int min = 3;
int max = 7;

#filter1
char class[] = "endPointFilter";
int min = 1;
int max = 1;

#metric0
char name[] = "pathCompletionMetric";
double min = 0;
double max = 1;
double afdi = 0.05;
int priority = 0;
char op[] = ">=";
double thresh = 1;

#metric1
char name[] = "actuatorSaturationMetric";
enum mode = MAX;
double min = 0;
double max = 10;
double afdi = -0.2;
int priority = 1;
char op[] = "<=";
double thresh = 1;

#metric2
char name[] = "massMetric";
double min = 0;
double max = 100;
double afdi = -2;
int priority = 2;
char op[] = "NOP";
