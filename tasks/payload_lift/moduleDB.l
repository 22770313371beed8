; payload_lift module database: the joints and links the pm may insert or substitute
; (docs/operators.md). Joints come in two sizes, so that the pm can put strong actuators where
; the load is and light ones elsewhere: largeRevoluteJoint (RE 40, RE 65, F 2260 motors with
; GP 42 .. GP 62 gearheads: 11 .. 75 N m peak) and revoluteJointMat (RE 25, RE 36, F 2260 with
; GP 16 .. GP 42: 0.3 .. 22.5 N m). A selection ival picks its list member modulo the list's
; length (docs/componentdb.md): 3 bits cover the 4 large motors, 7 large gearheads and 6
; materials, 2 bits the 4 motors and 4 gearheads of revoluteJointMat.
(
 (inlineRevolute largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 0) (var 0 7 3 0) (var 0.03 0.06 2 1) (var 0.05 0.08 2 1) (const 0.004 0.004 1 0)) nil)
 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 0) (var 0 7 3 0) (var 0.03 0.06 2 1) (var 0.05 0.08 2 1) (const 0.004 0.004 1 0)) nil)
 (rightAngleJoint largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 0) (var 0 7 3 0) (var 0.03 0.06 2 1) (var 0.05 0.08 2 1) (const 0.004 0.004 1 0)) nil)
 (inlineRevolute revoluteJointMat
   ((var 0 3 2 0) (var 0 3 2 0) (var 0 7 3 0) (var 0.02 0.05 2 1) (var 0.04 0.06 2 1) (const 0.003 0.003 1 0)) nil)
 (offsetElbow revoluteJointMat
   ((var 0 3 2 0) (var 0 3 2 0) (var 0 7 3 0) (var 0.02 0.05 2 1) (var 0.04 0.06 2 1) (const 0.003 0.003 1 0)) nil)
 (hollowTube materialList1
   ((var 0 7 3 0) (var 0.1 0.6 4 5) (var 0.04 0.07 2 1) (const 0.004 0.004 1 0)) nil)
 (elbowLink2 materialList1
   ((var 0 7 3 0) (var 0.1 0.6 4 5) (var 0.02 0.2 2 0) (var 0.04 0.07 2 1) (const 0.004 0.004 1 0)) nil)
)
