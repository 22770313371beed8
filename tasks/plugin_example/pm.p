// plugin_example synthesis: evolve a fixed-base arm that traces the plugin's circle, with few
// links (the plugin's linkCountMetric) and light. Load the plugin with --plugin (docs/plugins.md).
int readPopulation = 0;
int numTaskParams = 0;
char evalType[] = "circleEvaluator";
char evalParamFile[] = "eval.p";
char componentDBFilename[] = "../../components/d2k.db";
char moduleDBFilename[] = "moduleDB.l";
char kernelFilename[] = "kernel.l";

int popSize = 16;
int initPopSize = 32;
int maxIndividuals = 6000;
int stageLimit = 100;
int minLimit = 40;
int debugLimit = 200;

int numFilters = 2;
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

#metric0
char name[] = "pathCompletionMetric";
double min = 0;
double max = 1;
double afdi = 0.05;
int priority = 0;
char op[] = ">=";
double thresh = 1;

#metric1
char name[] = "linkCountMetric";
double min = 0;
double max = 6;
double afdi = -1;
int priority = 1;
char op[] = "<=";
double thresh = 2;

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
double afdi = -1;
int priority = 0;
char op[] = "<=";
double thresh = 0;

#metric4
char name[] = "jointLimitMetric";
double min = 0;
double max = 100;
double afdi = -1;
int priority = 0;
char op[] = "<=";
double thresh = 0;
