// payload_synth: the payload_lift task (tasks/payload_lift/eval.p) cut short for a synthesis
// test: only the lift from the pick point, 0.25 m straight up, and 6 s of simulated time,
// so that a design that cannot do it fails sooner. The box, solver and controllers are the same.
char evalType[] = "pathEvaluator";

#evaluator
int numComponents = 6;
double dt = 0.005;           // s
double simTimeout = 6.0;     // s of simulated time
double maxRealtime = 30.0;   // s of wall clock per evaluation
int numTaskParams = 0;

#pathEvaluator
int useDynamicSimulation = 1;
int numEndPoints = 1;
int numBasePoses = 1;
int doBaseMoves = 0;
int baseFixed = 1;
double originPosX = 0;
double originPosY = 0;
double originPosZ = 0;

#evComponent0
char class[] = "rungeKutta4";
char label[] = "dynamicSolver";

#evComponent1
char class[] = "sriController";
double mu = 0.1;
double lambda0 = 0.0003;
double minrate = 0.0001;
int doGradientDescent = 1;
double ignoreLimitThresh = 0.1;
double gradientStepSize = 0.001;

#evComponent2
char class[] = "pidController";
double kp = 300;             // 1/s^2
double kd = 30;              // 1/s
double ki = 1000;            // 1/s^3

#evComponent3
char class[] = "payload";
char label[] = "box";
char payloadFilename[] = "../../../tasks/payload_lift/box.txt";   // 0.15 x 0.10 x 0.10 m of aluminium: 4.05 kg
float colorR = 0.2;
float colorG = 0.5;
float colorB = 0.9;

#evComponent4
char class[] = "path";
char label[] = "lift";
int pathNum = 0;
int endPtNum = 0;
double vel = 0.3;           // m/s
double omega = 1.0;         // rad/s
double maxAcc = 1.0;        // m/s^2
double maxOmegaDot = 3.0;   // rad/s^2
int useSameTol = 1;
double tol = 0.005;         // m
double vTol = 0.02;         // m/s
double angleTol = 0.05;     // rad
char pathFilename[] = "path.txt";
int usePayload = 1;
char payloadLabel[] = "box";
int alignPayload = 1;
int payloadConnectorID = 0;

#evComponent5
char class[] = "collisionDetector";
int checkSelfCollisions = 1;
int readObstacles = 0;
int checkJointLimits = 1;
