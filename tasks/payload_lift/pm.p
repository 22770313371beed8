// payload_lift synthesis: evolve, from a base and a tool (kernel.l), a fixed-base arm that
// carries the 4 kg box of eval.p along its path in dynamic simulation; then one whose motors
// are never asked for more than their peak torque; then a light one. Requirement
// Prioritization: the groups are completion with no collision and no joint-limit violation
// (priority 0), actuator saturation (1), mass (2).
// The default run takes about a minute on two cores (tasks/README.md).
int readPopulation = 0;
int numTaskParams = 0;
char evalType[] = "pathEvaluator";
char evalParamFile[] = "eval.p";
char componentDBFilename[] = "../../components/d2k.db";
char moduleDBFilename[] = "moduleDB.l";
char kernelFilename[] = "kernel.l";

int popSize = 40;
int initPopSize = 120;
int creationTimeout = 100000;  // most kernels grown at random have too few joints for dofFilter
int maxIndividuals = 6000;
int minLimit = 150;
int stageLimit = 300;
int debugLimit = 4000;   // 9 of seeds 1..10 end feasible, 4 of them after evaluation 1,200; at most 151 s on two idle cores (docs/synthesis-quality.md)
// arm_path's GA settings (docs/synthesis-quality.md): twice Darwin2K's parameter mutation
// rate, and a MAX saturation term that doubles for every 0.05 less (#metric3)
double paramMutationRate = 0.05;

int numFilters = 3;
int numMetrics = 8;
enum selectionMode = req;

// five joints at least: the tool must stay pointing down while it moves in x, y and z
#filter0
char class[] = "dofFilter";
int min = 5;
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

// shaping only (NOP): an arm too heavy for its motors never reaches the start of the path,
// so completion alone is 0 for nearly every early design and gives selection nothing to go
// on. Metric 1 ranks them by how close their motors come to holding the arm and the box (AVG,
// not MAX: a PID that falls behind winds up, and its MAX says little); metric 2, clipped at
// 3 s, keeps that from favouring arms that stop at once (stuck) and so saturate nothing.
// Every arm that completes the path takes longer than 3 s, so metric 2 is then the same
// for all of them.
#metric1
char name[] = "actuatorSaturationMetric";
enum mode = AVG;
double min = 0;
double max = 20;
double afdi = -1;
int priority = 0;
char op[] = "NOP";

#metric2
char name[] = "timeMetric";
double min = 0;
double max = 3;
double afdi = 0.5;
int priority = 0;
char op[] = "NOP";

#metric3
char name[] = "actuatorSaturationMetric";
enum mode = MAX;
double min = 0;
double max = 10;
double afdi = -0.05;
int priority = 1;
char op[] = "<=";
double thresh = 1;

#metric4
char name[] = "massMetric";
double min = 0;
double max = 100;
double afdi = -2;
int priority = 2;
char op[] = "NOP";

// a robot that runs through itself or past its joint stops has not done the task: both
// counts are requirements of the first group, with completion (issue 22, docs/synthesis-quality.md)
#metric5
char name[] = "collisionMetric";
double min = 0;
double max = 100;
double afdi = -10;
int priority = 0;
char op[] = "<=";
double thresh = 0;

#metric6
char name[] = "jointLimitMetric";
double min = 0;
double max = 100;
double afdi = -10;
int priority = 0;
char op[] = "<=";
double thresh = 0;

// shaping only (NOP): completion is 0 for every arm that never reaches the start of the path
// (most early arms are too short or too weak to get there); this ranks them by how close
// their tool came (startDistanceMetric, m; 10 cm closer doubles the fitness term)
#metric7
char name[] = "startDistanceMetric";
double min = 0;
double max = 2;
double afdi = -0.1;
int priority = 0;
char op[] = "NOP";
