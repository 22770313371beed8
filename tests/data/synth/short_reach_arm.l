; A 6-joint arm the payload_lift GA made (seed 2, filtered by mobilityFilter): it moves in all
; six directions but is too short to reach the start of the path; its tool creeps towards
; it until simTimeout (tests/sim/start_distance_test.cc).
((fixedBase nil ((0 1 1 var inherit (var 0 270 2 0))))
 (offsetElbow largeRevoluteJoint ((var 0 7 3 2) (var 0 7 3 5) (var 0 7 3 2) (var 0.03 0.06 2 0) (var 0.05 0.08 2 0) (const 0.004 0.004 1 0)) ((0 2 1 var inherit (var 0 270 2 0))))
 (offsetElbow revoluteJointMat ((var 0 3 2 1) (var 0 3 2 3) (var 0 7 3 2) (var 0.02 0.05 2 1) (var 0.04 0.06 2 2) (const 0.003 0.003 1 0)) ((0 3 0 var inherit (var 0 270 2 0))))
 (inlineRevolute revoluteJointMat ((var 0 3 2 0) (var 0 3 2 1) (var 0 7 3 3) (var 0.02 0.05 2 1) (var 0.04 0.06 2 2) (const 0.003 0.003 1 0)) ((1 4 0 var right (var 0 270 2 0))))
 (offsetElbow revoluteJointMat ((var 0 3 2 2) (var 0 3 2 3) (var 0 7 3 3) (var 0.02 0.05 2 0) (var 0.04 0.06 2 1) (const 0.003 0.003 1 0)) ((1 5 1 var inherit (var 0 270 2 0))))
 (rightAngleJoint largeRevoluteJoint ((var 0 7 3 0) (var 0 7 3 2) (var 0 7 3 7) (var 0.03 0.06 2 0) (var 0.05 0.08 2 1) (const 0.004 0.004 1 0)) ((0 6 0 var inherit (var 0 270 2 0))))
 (offsetElbow revoluteJointMat ((var 0 3 2 2) (var 0 3 2 1) (var 0 7 3 6) (var 0.02 0.05 2 0) (var 0.04 0.06 2 3) (const 0.003 0.003 1 0)) ((1 7 0 var inherit (var 0 270 2 0))))
 (simpleTool ((var 0.05 0.15 2 0)) nil))
