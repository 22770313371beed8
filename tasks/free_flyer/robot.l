; A hand-made servicing spacecraft for the free_flyer task: a free-flying base (virtualBase)
; carrying a 0.3 m hollow aluminium body (squarePrism, 26 kg), with a 6-DOF arm on top: waist
; yaw, shoulder and elbow pitch, and a roll-pitch-roll wrist with a simple tool.
(
 (virtualBase nil ((0 1 0 const inherit (const 0 0 1 0))))
 (squarePrism ((const 0.5 0.5 1 0) (const 0.5 0.5 1 0)) ((1 2 0 const inherit (const 0 0 1 0))))
 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.003 0.003 1 0))
   ((1 3 0 const inherit (const 0 0 1 0))))
 (offsetElbow revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.04 0.04 1 0) (const 0.06 0.06 1 0) (const 0.003 0.003 1 0))
   ((1 4 0 const inherit (const 0 0 1 0))))
 (hollowTube materialList1
   ((var 0 3 2 0) (var 0.2 0.6 4 7) (const 0.06 0.06 1 0) (const 0.003 0.003 1 0))
   ((1 5 0 const inherit (const 0 0 1 0))))
 (offsetElbow revoluteJointMat
   ((var 0 3 2 1) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.04 0.04 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 6 0 const inherit (const 0 0 1 0))))
 (hollowTube materialList1
   ((var 0 3 2 0) (var 0.2 0.6 4 6) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 7 0 const inherit (const 0 0 1 0))))
 (inlineRevolute revoluteJointMat
   ((var 0 3 2 0) (var 0 3 2 0) (var 0 3 2 0)
    (const 0.02 0.02 1 0) (const 0.04 0.04 1 0) (const 0.002 0.002 1 0))
   ((1 8 0 const inherit (const 0 0 1 0))))
 (offsetElbow revoluteJointMat
   ((var 0 3 2 0) (var 0 3 2 0) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.04 0.04 1 0) (const 0.002 0.002 1 0))
   ((1 9 0 const inherit (const 0 0 1 0))))
 (inlineRevolute revoluteJointMat
   ((var 0 3 2 0) (var 0 3 2 0) (var 0 3 2 0)
    (const 0.02 0.02 1 0) (const 0.04 0.04 1 0) (const 0.002 0.002 1 0))
   ((1 10 0 const inherit (const 0 0 1 0))))
 (simpleTool ((const 0.1 0.1 1 0)) nil)
)
