; a rover carrying a rigid 0.5 m mast with a tool on top: its tool pose is the chassis pose
; plus a fixed offset, so the base pose that puts the tool on a via point follows by hand
(
 (simpleRoverBase ((const 0.6 0.6 1 0) (const 0.3 0.3 1 0) (const 0.5 0.5 1 0))
   ((0 1 0 const inherit (const 0 0 1 0))))
 (hollowTube materialList1
   ((var 0 3 2 0) (const 0.5 0.5 1 0) (const 0.06 0.06 1 0) (const 0.003 0.003 1 0))
   ((1 2 0 const inherit (const 0 0 1 0))))
 (simpleTool ((const 0.1 0.1 1 0)) nil)
)
