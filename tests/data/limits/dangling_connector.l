; expect: 4:2: expected a connector id of simpleTool in 0..0, found 7
; the base's attachment names connector 7 of a tool that has only connector 0
((fixedBase nil ((0 1 7 const inherit (const 0 0 1 0))))
 (simpleTool ((const 0.05 0.05 1 0)) nil))
