// plugin_example: a fixed-base arm traces a circle over a table, the path made by the
// plugin's circleEvaluator (load it with --plugin, docs/plugins.md).
char evalType[] = "circleEvaluator";

#evaluator
int numComponents = 3;
double dt = 0.01;            // s
double simTimeout = 20.0;    // s of simulated time
double maxRealtime = 30.0;   // s of wall clock per evaluation
int numTaskParams = 0;

#circleEvaluator
int useDynamicSimulation = 0;
int numEndPoints = 1;
int numBasePoses = 1;
int baseFixed = 1;
double centerX = 0.45;       // m
double centerY = 0.1;
double centerZ = 0.6;
double radius = 0.1;         // m
int numPoints = 12;
double toolOrientationR = 0; // the tool points straight down
double toolOrientationI = 1;
double toolOrientationJ = 0;
double toolOrientationK = 0;
double vel = 0.3;            // m/s
double tol = 0.005;          // m

#evComponent0
char class[] = "DEsolver";
char label[] = "kinematicSolver";

#evComponent1
char class[] = "sriController";

#evComponent2
char class[] = "collisionDetector";
int checkSelfCollisions = 1;
int checkJointLimits = 1;
