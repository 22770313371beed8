; expect: 3:2: expected a connector id of fixedBase in 0..0, found 5
; the base attaches its child at connector 5; a fixedBase has only connector 0
((fixedBase nil ((5 1 0 const inherit (const 0 0 1 0))))
 (simpleTool ((const 0.05 0.05 1 0)) nil))
