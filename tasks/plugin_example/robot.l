; plugin_example: the arm_path arm with its upper arm a solidBar, the plugin's module type
; (material, length, width). Modules are listed base first; each
; attachment is (parentConnector childModule childConnector const|var left|right|inherit twist)
; with the twist in degrees.
(
 (fixedBase nil ((0 1 0 const inherit (const 0 0 1 0))))
 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.003 0.003 1 0))
   ((1 2 0 const inherit (const 0 0 1 0))))
 (offsetElbow revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.04 0.04 1 0) (const 0.06 0.06 1 0) (const 0.003 0.003 1 0))
   ((1 3 0 const inherit (const 0 0 1 0))))
 (solidBar materialList1
   ((var 0 3 2 0) (var 0.2 0.6 4 7) (const 0.03 0.03 1 0))
   ((1 4 0 const inherit (const 0 0 1 0))))
 (offsetElbow revoluteJointMat
   ((var 0 3 2 1) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.04 0.04 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 5 0 const inherit (const 0 0 1 0))))
 (hollowTube materialList1
   ((var 0 3 2 0) (var 0.2 0.6 4 6) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 6 0 const inherit (const 0 0 1 0))))
 (inlineRevolute revoluteJointMat
   ((var 0 3 2 0) (var 0 3 2 0) (var 0 3 2 0)
    (const 0.02 0.02 1 0) (const 0.04 0.04 1 0) (const 0.002 0.002 1 0))
   ((1 7 0 const inherit (const 0 0 1 0))))
 (offsetElbow revoluteJointMat
   ((var 0 3 2 0) (var 0 3 2 0) (var 0 3 2 0)
    (const 0.03 0.03 1 0) (const 0.04 0.04 1 0) (const 0.002 0.002 1 0))
   ((1 8 0 const inherit (const 0 0 1 0))))
 (inlineRevolute revoluteJointMat
   ((var 0 3 2 0) (var 0 3 2 0) (var 0 3 2 0)
    (const 0.02 0.02 1 0) (const 0.04 0.04 1 0) (const 0.002 0.002 1 0))
   ((1 9 0 const inherit (const 0 0 1 0))))
 (simpleTool ((const 0.1 0.1 1 0)) nil)
)
