; plugin_example synthesis kernel (arm_path's): a fixed base holding a tool. The pm inserts joints and links
; (from moduleDB.l) between them.
(
 (fixedBase nil ((0 1 0 var inherit (const 0 0 1 0))))
 (simpleTool ((var 0.05 0.2 2 1)) nil)
)
