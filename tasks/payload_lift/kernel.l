; payload_lift synthesis kernel: a fixed base holding a tool; the tool's tip takes the box
; (eval.p: the path carries the payload on end point 0). The pm inserts joints and links
; (from moduleDB.l) between them.
(
 (fixedBase nil ((0 1 0 var inherit (var 0 270 2 0))))
 (simpleTool ((var 0.05 0.15 2 1)) nil)
)
