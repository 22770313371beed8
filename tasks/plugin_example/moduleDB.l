; plugin_example module database: arm_path's joints, and the plugin's solidBar in place of a tube.
(
 (inlineRevolute revoluteJointMat
   ((var 0 3 2 0) (var 0 3 2 0) (var 0 3 2 0) (var 0.02 0.08 2 1) (var 0.04 0.07 2 1) (const 0.003 0.003 1 0)) nil)
 (offsetElbow revoluteJointMat
   ((var 0 3 2 0) (var 0 3 2 0) (var 0 3 2 0) (var 0.02 0.08 2 1) (var 0.04 0.07 2 1) (const 0.003 0.003 1 0)) nil)
 (solidBar materialList1
   ((var 0 3 2 0) (var 0.1 0.6 4 5) (var 0.02 0.04 2 1)) nil)
)
