; free_flyer synthesis kernel: the spacecraft (a free-flying virtualBase carrying a 0.5 m
; hollow aluminium body, held by const attachments) and a tool. The pm inserts joints and
; links (from moduleDB.l) between the body and the tool.
(
 (virtualBase nil ((0 1 0 const inherit (const 0 0 1 0))))
 (squarePrism ((const 0.5 0.5 1 0) (const 0.5 0.5 1 0)) ((1 2 0 var inherit (const 0 0 1 0))))
 (simpleTool ((var 0.05 0.2 2 1)) nil)
)
