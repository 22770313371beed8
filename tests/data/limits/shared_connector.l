; expect: 5:43: expected each connector of module 1 to hold at most one child, found connector 1 used again
; the joint's output connector carries both the tube and the tool
((fixedBase nil ((0 1 0 const inherit (const 0 0 1 0))))
 (inlineRevolute revoluteJointMat ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0) (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.003 0.003 1 0))
   ((1 2 0 const inherit (const 0 0 1 0)) (1 3 0 const inherit (const 0 0 1 0))))
 (hollowTube materialList1 ((var 0 3 2 0) (const 0.3 0.3 1 0) (const 0.06 0.06 1 0) (const 0.003 0.003 1 0)) nil)
 (simpleTool ((const 0.05 0.05 1 0)) nil))
