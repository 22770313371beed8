// expect: <file>:12:15: expected a metric class name (pathCompletionMetric, pathErrorMetric, orientationErrorMetric, actuatorSaturationMetric, continuousSaturationMetric, massMetric, energyMetric, powerMetric, timeMetric, collisionMetric, jointLimitMetric, linkDeflectionMetric, dofMetric, startDistanceMetric) for `name`, found an empty string
int readPopulation = 0;
int numTaskParams = 0;
char evalType[] = "pathEvaluator";
char evalParamFile[] = "eval.p";
char componentDBFilename[] = "/opt/d2k/components/d2k.db";
char moduleDBFilename[] = "modules/moduleDB";
char kernelFilename[] = "kernel.l";
int numMetrics = 1;

#metric0
char name[] = "";
double min = 0;
double max = 1;
double afdi = 0.1;
int priority = 0;
