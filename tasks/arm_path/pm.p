// arm_path synthesis: evolve a fixed-base arm that traces the path of eval.p, then make it
// able to do so with its own motors, then light. Requirement Prioritization: the groups are
// completion with no collision and no joint-limit violation (priority 0), actuator
// saturation (1), mass (2).
int readPopulation = 0;
int numTaskParams = 0;
char evalType[] = "pathEvaluator";
char evalParamFile[] = "eval.p";
char componentDBFilename[] = "../../components/d2k.db";
char moduleDBFilename[] = "moduleDB.l";
char kernelFilename[] = "kernel.l";

int popSize = 40;
int initPopSize = 160;
int maxIndividuals = 6000;
int creationTimeout = 100000;  // two in three random arms fail dofFilter or mobilityFilter
int stageLimit = 600;
// the GA's settings, measured over seeds (docs/synthesis-quality.md): the next group starts 50
// evaluations after the first design feasible for this one (300 spent a quarter of the old
// budget waiting), and starts with the population it has (a fill with fresh random designs
// cost 40 evaluations of arms that mostly cannot even complete the path)
int minLimit = 50;
int fillAtStartOfGroup = 0;
int debugLimit = 6000;   // the default run: 2 to 8 s on two idle cores, most stop sooner (stageLimit)
// group 1 is a crawl of parameter changes on one topology towards MAX saturation 1: twice
// Darwin2K's parameter mutation rate, and a saturation term that doubles for every 0.05 less
// (median first feasible 506 -> 380 on seeds 1..20, 506 -> 362 on 21..40)
double paramMutationRate = 0.05;

int numFilters = 3;
int numMetrics = 5;
enum selectionMode = req;

#filter0
char class[] = "dofFilter";
int min = 3;
int max = 7;

#filter1
char class[] = "endPointFilter";
int min = 1;
int max = 1;

// arms whose joints line up (roll joints in a row) count as DOFs but cannot hold the tool's
// orientation along the path: every tool must move in all 6 directions (docs/operators.md)
#filter2
char class[] = "mobilityFilter";
int min = 6;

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
double afdi = -0.05;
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

// a robot that runs through itself or past its joint stops has not done the task: both
// counts are requirements of the first group, with completion (issue 22, docs/synthesis-quality.md)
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
