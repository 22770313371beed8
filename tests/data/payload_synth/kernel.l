; payload_synth kernel: the arm of tasks/payload_lift/robot.l with every motor, gearhead and
; material drawn anew by the pm (var ivals) and var attachments (the pm may insert and delete
; modules; the twists stay). The test asks the pm to choose actuators that carry the box.
(
 (fixedBase nil ((0 1 0 var inherit (const 270 270 1 0))))
 (inlineRevolute largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 2 0 var inherit (const 0 0 1 0))))
 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 2) (var 0 7 3 6) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 3 0 var inherit (const 270 270 1 0))))
 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.6 0.6 1 0) (const 0.02 0.02 1 0) (const 0.07 0.07 1 0) (const 0.004 0.004 1 0))
   ((1 4 0 var inherit (const 270 270 1 0))))
 (offsetElbow largeRevoluteJoint
   ((var 0 7 3 0) (var 0 7 3 4) (var 0 7 3 0)
    (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 5 0 var inherit (const 0 0 1 0))))
 (hollowTube materialList1
   ((var 0 7 3 0) (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.004 0.004 1 0))
   ((1 6 0 var inherit (const 0 0 1 0))))
 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 7 0 var inherit (const 0 0 1 0))))
 (offsetElbow revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.04 0.04 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 8 0 var inherit (const 90 90 1 0))))
 (elbowLink2 materialList1
   ((var 0 7 3 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 9 0 var inherit (const 180 180 1 0))))
 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 10 0 var inherit (const 0 0 1 0))))
 (simpleTool ((const 0.08 0.08 1 0)) nil)
)
