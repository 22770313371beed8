// arm_anchor: the exhaustive anchor of docs/synthesis-quality.md. The arm_path task (its
// eval.p, unchanged) with a fixed-topology kernel whose 16,384 designs
// tools/bench_exhaustive_anchor evaluates one by one to find the true optimum, the lightest
// design that meets every requirement; the GA must come within 5 % of it with a tenth of the
// space. The requirements and metrics are those of tasks/arm_path/pm.p.
int readPopulation = 0;
int numTaskParams = 0;
char evalType[] = "pathEvaluator";
char evalParamFile[] = "../arm_path/eval.p";
char componentDBFilename[] = "../../components/d2k.db";
char moduleDBFilename[] = "moduleDB.l";
char kernelFilename[] = "kernel.l";

int popSize = 40;
int initPopSize = 80;
int maxIndividuals = 1638;
int stageLimit = 1638;
int minLimit = 50;
int fillAtStartOfGroup = 0;
int debugLimit = 1638;   // a tenth of the space

// the topology is the kernel's: only parameters change
double insertionRate = 0;
double deletionRate = 0;
double replacementRate = 0;
double permutationRate = 0;
double attMutationRate = 0;

int numFilters = 0;
int numMetrics = 5;
enum selectionMode = req;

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

#metric3
char name[] = "collisionMetric";
double min = 0;
double max = 100;
double afdi = -10;
int priority = 0;
char op[] = "<=";
double thresh = 0;

#metric4
char name[] = "jointLimitMetric";
double min = 0;
double max = 100;
double afdi = -10;
int priority = 0;
char op[] = "<=";
double thresh = 0;
