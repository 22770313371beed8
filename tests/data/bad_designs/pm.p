// bad designs: evaluate the eight designs of pop.l (readPopulation) on eval.p, then one batch
// of their children; every design that cannot be simulated must end as a failed row of
// evaluations.csv with its reason, and the run must finish.
int readPopulation = 1;
char popFilename[] = "pop.l";
int numTaskParams = 0;
char evalType[] = "pathEvaluator";
char evalParamFile[] = "eval.p";
char componentDBFilename[] = "../../../components/d2k.db";
char moduleDBFilename[] = "../../../tasks/arm_path/moduleDB.l";
char kernelFilename[] = "../../../tasks/payload_lift/robot.l";

int popSize = 8;
int debugLimit = 24;         // the 8 designs of pop.l and one batch of 16 children

int numFilters = 0;
int numMetrics = 3;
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
char name[] = "collisionMetric";
double min = 0;
double max = 1000;
double afdi = -1;
int priority = 0;
char op[] = "<=";
double thresh = 0;

#metric2
char name[] = "massMetric";
double min = 0;
double max = 100;
double afdi = -2;
int priority = 1;
char op[] = "NOP";
