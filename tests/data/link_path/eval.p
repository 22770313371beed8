// link_path: a relativePath in the frame of a box resting in the world, with computeLinkPath:
// the tool turns a quarter turn about the vertical while moving 0.2 m along the box's y axis,
// and the box's centre of mass moves on a straight line as seen from the tool (kinematic).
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
int numBasePoses = 1;
int baseFixed = 1;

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
char class[] = "payload";
char label[] = "box";
char payloadFilename[] = "box.txt";
double originPosX = 0.45;
double originPosY = -0.1;
double originPosZ = 0.3;

#evComponent3
char class[] = "relativePath";
char label[] = "turn";
int pathNum = 0;
int endPtNum = 0;
double vel = 0.2;           // m/s
double omega = 1.0;         // rad/s
double maxAcc = 1.0;        // m/s^2
double maxOmegaDot = 2.0;   // rad/s^2
int useSameTol = 1;
double tol = 0.005;         // m
double vTol = 0.02;         // m/s
double angleTol = 0.05;     // rad
char pathFilename[] = "turn.txt";
char relativePayloadLabel[] = "box";
int computeLinkPath = 1;
