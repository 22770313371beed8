// expect: <file>:11:1: missing required variable `double min` in context #metric0
int readPopulation = 0;
int numTaskParams = 0;
char evalType[] = "pathEvaluator";
char evalParamFile[] = "eval.p";
char componentDBFilename[] = "/opt/d2k/components/d2k.db";
char moduleDBFilename[] = "modules/moduleDB";
char kernelFilename[] = "kernel.l";
int numMetrics = 1;

#metric0
char name[] = "pathCompletionMetric";
double max = 1;
double afdi = 0.1;
int priority = 0;
