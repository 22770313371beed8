// free_flyer: a servicing arm on a small free-flying spacecraft traces a path on a target in
// the inertial frame, in zero g (ffEvaluator). Nothing holds the spacecraft: every motion of
// the arm pushes and turns it, and the ffController plans the arm's rates with the
// generalized Jacobian so that the tool stays on the path while the body drifts.
char evalType[] = "ffEvaluator";

#evaluator
int numComponents = 6;
double dt = 0.005;           // s
double simTimeout = 20.0;    // s of simulated time
double maxRealtime = 30.0;   // s of wall clock per evaluation
int numTaskParams = 0;

#ffEvaluator
int useDynamicSimulation = 1;
int numEndPoints = 1;
int numBasePoses = 2;         // two path groups, the second from where the first left the robot
double originPosX = 0;       // the spacecraft starts at rest here, 1 m above the (unused) floor
double originPosY = 0;
double originPosZ = 1.0;

#evComponent0
char class[] = "rungeKutta4";
char label[] = "dynamicSolver";

#evComponent1
char class[] = "ffController";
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
char class[] = "path";
char label[] = "inspect";
int pathNum = 0;
int endPtNum = 0;
double vel = 0.25;          // m/s
double omega = 1.0;         // rad/s
double maxAcc = 1.0;        // m/s^2
double maxOmegaDot = 3.0;   // rad/s^2
int useSameTol = 1;
double tol = 0.005;         // m
double vTol = 0.02;         // m/s
double angleTol = 0.05;     // rad
char pathFilename[] = "path.txt";

#evComponent4
char class[] = "collisionDetector";
int checkSelfCollisions = 1;
int readObstacles = 0;
int checkJointLimits = 1;

#evComponent5
char class[] = "path";
char label[] = "seam2";
int pathNum = 1;
int endPtNum = 0;
double vel = 0.25;          // m/s
double omega = 1.0;         // rad/s
double maxAcc = 1.0;        // m/s^2
double maxOmegaDot = 3.0;   // rad/s^2
int useSameTol = 1;
double tol = 0.005;         // m
double vTol = 0.02;         // m/s
double angleTol = 0.05;     // rad
char pathFilename[] = "seam2.txt";
