// Unit disk about the origin, all quadrilaterals.
// Physical tags (= boundary ids): 1 circle; surface 10. Curved boundaries: "1: sphere 0 0".
r = 1.0; h = 0.3;
Point(1) = {0, 0, 0, h};
For k In {0:3}
  Point(10 + k) = {r * Cos(k * Pi / 2), r * Sin(k * Pi / 2), 0, h};
EndFor
For k In {0:3}
  Circle(10 + k) = {10 + k, 1, 10 + (k + 1) % 4};
EndFor
Curve Loop(1) = {10, 11, 12, 13};
Plane Surface(1) = {1};
Physical Curve(1) = {10, 11, 12, 13};
Physical Surface(10) = {1};
Mesh.Algorithm = 6;
Mesh.RecombineAll = 1;
Mesh.SubdivisionAlgorithm = 1;
