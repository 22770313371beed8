// base_search: a mobile robot must find its base pose for each of two path groups, both out of
// reach from where it starts (kinematic simulation). baseFixed is set by the tests.
char evalType[] = "pathEvaluator";

#evaluator
int numComponents = 4;
double dt = 0.01;            // s
double simTimeout = 20.0;    // s of simulated time
double maxRealtime = 30.0;   // s of wall clock per evaluation
int numTaskParams = 0;

#pathEvaluator
int useDynamicSimulation = 0;
int numEndPoints = 1;
int numBasePoses = 2;
int doBaseMoves = 1;
int baseFixed = 0;

#evComponent0
char class[] = "DEsolver";
char label[] = "kinematicSolver";

#evComponent1
char class[] = "sriController";
double mu = 0.1;
double lambda0 = 0.0003;
double minrate = 0.0001;
int doGradientDescent = 1;
double ignoreLimitThresh = 0.1;
double gradientStepSize = 0.001;

#evComponent2
char class[] = "path";
char label[] = "east";
int pathNum = 0;
int endPtNum = 0;
double vel = 0.4;           // m/s
double omega = 1.5;         // rad/s
double maxAcc = 1.5;        // m/s^2
double maxOmegaDot = 4.0;   // rad/s^2
int useSameTol = 1;
double tol = 0.005;         // m
double vTol = 0.02;         // m/s
double angleTol = 0.05;     // rad
char pathFilename[] = "east.txt";

#evComponent3
char class[] = "path";
char label[] = "north";
int pathNum = 1;
int endPtNum = 0;
double vel = 0.4;           // m/s
double omega = 1.5;         // rad/s
double maxAcc = 1.5;        // m/s^2
double maxOmegaDot = 4.0;   // rad/s^2
int useSameTol = 1;
double tol = 0.005;         // m
double vTol = 0.02;         // m/s
double angleTol = 0.05;     // rad
char pathFilename[] = "north.txt";
