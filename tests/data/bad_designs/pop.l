; Designs that go wrong, for tests/synth/bad_designs_test.cc: the payload_lift arm
; (tasks/payload_lift/robot.l) and variants of it with absurd parameters, run by pm.p
; (readPopulation) on eval.p (payload_lift with simTimeout 6 s and checkSelfCollisions 0).
; Only the module named in each comment differs from the sound arm.

; 0 sound: the payload_lift arm; completes the lift in 5.06 s
(

 (fixedBase nil ((0 1 0 const inherit (const 270 270 1 0))))

 (inlineRevolute largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 2 0 const inherit (const 0 0 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 2) (var 0 7 3 6) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 3 0 const inherit (const 270 270 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.6 0.6 1 0) (const 0.02 0.02 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 4 0 const inherit (const 270 270 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 5 0 const inherit (const 0 0 1 0))))

 (hollowTube materialList1
   ((var 0 7 3 0) (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 6 0 const inherit (const 0 0 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 7 0 const inherit (const 0 0 1 0))))

 (offsetElbow revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.04 0.04 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 8 0 const inherit (const 90 90 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 9 0 const inherit (const 180 180 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 10 0 const inherit (const 0 0 1 0))))

 (simpleTool ((const 0.08 0.08 1 0)) nil)
)
nil

; 1 weak: robot_weak.l's gearheads at the shoulder and elbow cannot hold the box: the arm
; sags and never finishes (simTimeout)
(

 (fixedBase nil ((0 1 0 const inherit (const 270 270 1 0))))

 (inlineRevolute largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 2 0 const inherit (const 0 0 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 2) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 3 0 const inherit (const 270 270 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.6 0.6 1 0) (const 0.02 0.02 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 4 0 const inherit (const 270 270 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 2) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 5 0 const inherit (const 0 0 1 0))))

 (hollowTube materialList1
   ((var 0 7 3 0) (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 6 0 const inherit (const 0 0 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 7 0 const inherit (const 0 0 1 0))))

 (offsetElbow revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.04 0.04 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 8 0 const inherit (const 90 90 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 9 0 const inherit (const 180 180 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 10 0 const inherit (const 0 0 1 0))))

 (simpleTool ((const 0.08 0.08 1 0)) nil)
)
nil

; 2 exploding: a forearm 100 km thick (a solid rod: its wall is its radius): the first step gives
; non-finite positions
(

 (fixedBase nil ((0 1 0 const inherit (const 270 270 1 0))))

 (inlineRevolute largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 2 0 const inherit (const 0 0 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 2) (var 0 7 3 6) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 3 0 const inherit (const 270 270 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.6 0.6 1 0) (const 0.02 0.02 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 4 0 const inherit (const 270 270 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 5 0 const inherit (const 0 0 1 0))))

 (hollowTube materialList1
   ((var 0 7 3 0) (const 0.05 0.05 1 0) (const 1e5 1e5 1 0) (const 5e4 5e4 1 0))
   ((1 6 0 const inherit (const 0 0 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 7 0 const inherit (const 0 0 1 0))))

 (offsetElbow revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.04 0.04 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 8 0 const inherit (const 90 90 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 9 0 const inherit (const 180 180 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 10 0 const inherit (const 0 0 1 0))))

 (simpleTool ((const 0.08 0.08 1 0)) nil)
)
nil

; 3 exploding: a forearm 1e20 m long: MuJoCo finds its inertia and accelerations unusable
(

 (fixedBase nil ((0 1 0 const inherit (const 270 270 1 0))))

 (inlineRevolute largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 2 0 const inherit (const 0 0 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 2) (var 0 7 3 6) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 3 0 const inherit (const 270 270 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.6 0.6 1 0) (const 0.02 0.02 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 4 0 const inherit (const 270 270 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 5 0 const inherit (const 0 0 1 0))))

 (hollowTube materialList1
   ((var 0 7 3 0) (const 1e20 1e20 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 6 0 const inherit (const 0 0 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 7 0 const inherit (const 0 0 1 0))))

 (offsetElbow revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.04 0.04 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 8 0 const inherit (const 90 90 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 9 0 const inherit (const 180 180 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 10 0 const inherit (const 0 0 1 0))))

 (simpleTool ((const 0.08 0.08 1 0)) nil)
)
nil

; 4 MuJoCo rejects it: a forearm 1e-30 m thick (solid) has a tube of size 0
(

 (fixedBase nil ((0 1 0 const inherit (const 270 270 1 0))))

 (inlineRevolute largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 2 0 const inherit (const 0 0 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 2) (var 0 7 3 6) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 3 0 const inherit (const 270 270 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.6 0.6 1 0) (const 0.02 0.02 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 4 0 const inherit (const 270 270 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 5 0 const inherit (const 0 0 1 0))))

 (hollowTube materialList1
   ((var 0 7 3 0) (const 0.05 0.05 1 0) (const 1e-30 1e-30 1 0) (const 5e-31 5e-31 1 0))
   ((1 6 0 const inherit (const 0 0 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 7 0 const inherit (const 0 0 1 0))))

 (offsetElbow revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.04 0.04 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 8 0 const inherit (const 90 90 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 9 0 const inherit (const 180 180 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 10 0 const inherit (const 0 0 1 0))))

 (simpleTool ((const 0.08 0.08 1 0)) nil)
)
nil

; 5 MuJoCo rejects it: a forearm 1e150 m long leaves the elbow's output body no usable mass
(

 (fixedBase nil ((0 1 0 const inherit (const 270 270 1 0))))

 (inlineRevolute largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 2 0 const inherit (const 0 0 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 2) (var 0 7 3 6) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 3 0 const inherit (const 270 270 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.6 0.6 1 0) (const 0.02 0.02 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 4 0 const inherit (const 270 270 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 5 0 const inherit (const 0 0 1 0))))

 (hollowTube materialList1
   ((var 0 7 3 0) (const 1e150 1e150 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 6 0 const inherit (const 0 0 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 7 0 const inherit (const 0 0 1 0))))

 (offsetElbow revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.04 0.04 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 8 0 const inherit (const 90 90 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 9 0 const inherit (const 180 180 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 10 0 const inherit (const 0 0 1 0))))

 (simpleTool ((const 0.08 0.08 1 0)) nil)
)
nil

; 6 self-colliding: the wrist's bent link turned by 0 degrees instead of 90 folds the tool back
; into the wrist; checkSelfCollisions 0 counts the contacts, and the arm cannot follow the path
(

 (fixedBase nil ((0 1 0 const inherit (const 270 270 1 0))))

 (inlineRevolute largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 2 0 const inherit (const 0 0 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 2) (var 0 7 3 6) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 3 0 const inherit (const 270 270 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.6 0.6 1 0) (const 0.02 0.02 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 4 0 const inherit (const 270 270 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 5 0 const inherit (const 0 0 1 0))))

 (hollowTube materialList1
   ((var 0 7 3 0) (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 6 0 const inherit (const 0 0 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 7 0 const inherit (const 0 0 1 0))))

 (offsetElbow revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.04 0.04 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 8 0 const inherit (const 0 0 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 9 0 const inherit (const 180 180 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 10 0 const inherit (const 0 0 1 0))))

 (simpleTool ((const 0.08 0.08 1 0)) nil)
)
nil

; 7 stuck: a forearm 1000 km long: the tool is far from the path and stops short of it
(

 (fixedBase nil ((0 1 0 const inherit (const 270 270 1 0))))

 (inlineRevolute largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 2 0 const inherit (const 0 0 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 2) (var 0 7 3 6) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 3 0 const inherit (const 270 270 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.6 0.6 1 0) (const 0.02 0.02 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 4 0 const inherit (const 270 270 1 0))))

 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 5 0 const inherit (const 0 0 1 0))))

 (hollowTube materialList1
   ((var 0 7 3 0) (const 1e6 1e6 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 6 0 const inherit (const 0 0 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 7 0 const inherit (const 0 0 1 0))))

 (offsetElbow revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.04 0.04 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 8 0 const inherit (const 90 90 1 0))))

 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 9 0 const inherit (const 180 180 1 0))))

 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 10 0 const inherit (const 0 0 1 0))))

 (simpleTool ((const 0.08 0.08 1 0)) nil)
)
nil
