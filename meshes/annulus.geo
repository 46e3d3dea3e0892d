// Annulus 0.5 < r < 1 about the origin, all quadrilaterals.
// Physical tags (= boundary ids): 1 inner circle, 2 outer circle; surface 10.
// Curved boundaries in the scene: "1: sphere 0 0; 2: sphere 0 0".
ri = 0.5; ro = 1.0; h = 0.25;
Point(1) = {0, 0, 0, h};
For k In {0:3}
  Point(10 + k) = {ri * Cos(k * Pi / 2), ri * Sin(k * Pi / 2), 0, h};
  Point(20 + k) = {ro * Cos(k * Pi / 2), ro * Sin(k * Pi / 2), 0, h};
EndFor
For k In {0:3}
  Circle(10 + k) = {10 + k, 1, 10 + (k + 1) % 4};
  Circle(20 + k) = {20 + k, 1, 20 + (k + 1) % 4};
EndFor
Curve Loop(1) = {20, 21, 22, 23};
Curve Loop(2) = {10, 11, 12, 13};
Plane Surface(1) = {1, 2};
Physical Curve(1) = {10, 11, 12, 13};
Physical Curve(2) = {20, 21, 22, 23};
Physical Surface(10) = {1};
Mesh.Algorithm = 6;
Mesh.RecombineAll = 1;
Mesh.SubdivisionAlgorithm = 1;
