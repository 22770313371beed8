; expect: 5:5: expected a child module index greater than 1 (attachments point to later modules), found 1
; the waist joint attached to itself: the smallest cycle
((fixedBase nil ((0 1 0 const inherit (const 0 0 1 0))))
 (inlineRevolute revoluteJointMat ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0) (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.003 0.003 1 0))
   ((1 1 0 const inherit (const 0 0 1 0))))
 (simpleTool ((const 0.05 0.05 1 0)) nil))
