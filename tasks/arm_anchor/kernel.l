; arm_anchor: the design space of the exhaustive anchor (docs/synthesis-quality.md), small
; enough to evaluate every design. The topology and the fixed parameters are those of a
; feasible arm the GA found for tasks/arm_path (seed 8 of the default run); the pm's structural
; operators are off (pm.p), so the topology stays. What varies: the motor and the gearhead
; (codes 0..3 each, in the revoluteJointMat lists) of the waist and of the two elbows after
; the upright tube, and that tube's length (0.2, 0.3, 0.4 or 0.5 m):
; 16 x 16 x 16 x 4 = 16,384 designs.
((fixedBase nil ((0 1 1 const left (const 0 0 1 0))))
 (inlineRevolute revoluteJointMat ((var 0 3 2 3) (var 0 3 2 1) (const 0 3 2 0) (const 0.02 0.08 2 3) (const 0.04 0.07 2 2) (const 0.003 0.003 1 0)) ((0 2 1 const inherit (const 0 0 1 0))))
 (hollowTube materialList1 ((const 0 3 2 3) (var 0.2 0.5 2 1) (const 0.04 0.07 2 0) (const 0.003 0.003 1 0)) ((0 3 0 const left (const 0 0 1 0))))
 (offsetElbow revoluteJointMat ((var 0 3 2 3) (var 0 3 2 2) (const 0 3 2 1) (const 0.02 0.08 2 1) (const 0.04 0.07 2 0) (const 0.003 0.003 1 0)) ((1 4 1 const right (const 0 0 1 0))))
 (offsetElbow revoluteJointMat ((var 0 3 2 1) (var 0 3 2 0) (const 0 3 2 0) (const 0.02 0.08 2 1) (const 0.04 0.07 2 1) (const 0.003 0.003 1 0)) ((0 5 0 const inherit (const 0 0 1 0))))
 (inlineRevolute revoluteJointMat ((const 0 3 2 0) (const 0 3 2 2) (const 0 3 2 1) (const 0.02 0.08 2 3) (const 0.04 0.07 2 0) (const 0.003 0.003 1 0)) ((1 6 0 const left (const 0 0 1 0))))
 (offsetElbow revoluteJointMat ((const 0 3 2 0) (const 0 3 2 1) (const 0 3 2 0) (const 0.02 0.08 2 1) (const 0.04 0.07 2 2) (const 0.003 0.003 1 0)) ((1 7 0 const left (const 0 0 1 0))))
 (offsetElbow revoluteJointMat ((const 0 3 2 0) (const 0 3 2 1) (const 0 3 2 1) (const 0.02 0.08 2 3) (const 0.04 0.07 2 0) (const 0.003 0.003 1 0)) ((1 8 1 const inherit (const 0 0 1 0))))
 (inlineRevolute revoluteJointMat ((const 0 3 2 0) (const 0 3 2 0) (const 0 3 2 0) (const 0.02 0.08 2 2) (const 0.04 0.07 2 0) (const 0.003 0.003 1 0)) ((0 9 0 const inherit (const 0 0 1 0))))
 (simpleTool ((const 0.05 0.2 2 0)) nil))
