// The unit square, for examples/gmsh_background_field.cpp. Meshed alone it gives
// the background mesh (uniform, size h: half the width of the layer of the size
// field, so that the background samples it). With `-bgm sizes.msh` gmsh takes
// its sizes from the view of that file; `-setnumber view_only 1` makes the view
// the only source of sizes (not h at the corners, nor the boundary's sizes
// extended inside).
DefineConstant[ h = 0.01, view_only = 0 ];
If (view_only)
  Mesh.MeshSizeFromPoints = 0;
  Mesh.MeshSizeExtendFromBoundary = 0;
EndIf
Point(1) = {0, 0, 0, h};
Point(2) = {1, 0, 0, h};
Point(3) = {1, 1, 0, h};
Point(4) = {0, 1, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
