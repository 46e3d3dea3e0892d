// Hexahedral cylinder of radius 1 and height 2 along z (0 <= z <= 2): the
// recombined disk extruded in layers. Physical tags (= boundary ids): 1 lateral
// surface, 2 bottom, 3 top; volume 10. Curved boundaries: "1: cylinder 0 0 1 0 0 0".
r = 1.0; H = 2.0; h = 0.35;
Point(1) = {0, 0, 0, h};
For k In {0:3}
  Point(10 + k) = {r * Cos(k * Pi / 2), r * Sin(k * Pi / 2), 0, h};
EndFor
For k In {0:3}
  Circle(10 + k) = {10 + k, 1, 10 + (k + 1) % 4};
EndFor
Curve Loop(1) = {10, 11, 12, 13};
Plane Surface(1) = {1};
Mesh.Algorithm = 6;
Mesh.RecombineAll = 1;
Mesh.SubdivisionAlgorithm = 1;
out[] = Extrude {0, 0, H} { Surface{1}; Layers{6}; Recombine; };
// out[0] top surface, out[1] volume, out[2..5] lateral surfaces
Physical Surface(1) = {out[2], out[3], out[4], out[5]};
Physical Surface(2) = {1};
Physical Surface(3) = {out[0]};
Physical Volume(10) = {out[1]};
