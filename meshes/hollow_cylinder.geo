// Hollow cylinder R_i = 0.5 < r < R_o = 1, 0 <= z <= 0.25: a structured
// (transfinite) annulus of 4 x 4 cells around and 2 across, extruded along z in
// one layer of hexahedra; bottom and top meshes match, so the ends can be a
// periodic pair. A core-free domain for the 3D spiral/aster scenes (a line
// defect on the axis of the full cylinder: meshes/full_cylinder.geo).
// Physical tags (= boundary ids): 1 inner wall, 2 outer wall, 3 bottom (z = 0),
// 4 top (z = 0.25); volume 10.
// Curved boundaries in the scene: "1: cylinder 0 0 1 0 0 0; 2: cylinder 0 0 1 0 0 0".
ri = 0.5; ro = 1.0; height = 0.25; around = 5; across = 3; // nodes per quarter arc / radial line
Point(1) = {0, 0, 0};
For k In {0:3}
  Point(10 + k) = {ri * Cos(k * Pi / 2), ri * Sin(k * Pi / 2), 0};
  Point(20 + k) = {ro * Cos(k * Pi / 2), ro * Sin(k * Pi / 2), 0};
EndFor
For k In {0:3}
  Circle(10 + k) = {10 + k, 1, 10 + (k + 1) % 4};
  Circle(20 + k) = {20 + k, 1, 20 + (k + 1) % 4};
  Line(30 + k) = {10 + k, 20 + k};
EndFor
Transfinite Curve{10, 11, 12, 13, 20, 21, 22, 23} = around;
Transfinite Curve{30, 31, 32, 33} = across;
For k In {0:3}
  Curve Loop(40 + k) = {30 + k, 20 + k, -(30 + (k + 1) % 4), -(10 + k)};
  Plane Surface(40 + k) = {40 + k};
  Transfinite Surface{40 + k};
  Recombine Surface{40 + k};
EndFor
// One extrusion of the four sectors (shared sides once); per sector k the list
// holds top, volume and the sides in the order of its curve loop: radial,
// outer arc, radial, inner arc.
out[] = Extrude {0, 0, height} { Surface{40, 41, 42, 43}; Layers{1}; Recombine; };
inner[] = {}; outer[] = {}; top[] = {}; volume[] = {};
For k In {0:3}
  top[] += out[6 * k]; volume[] += out[6 * k + 1]; outer[] += out[6 * k + 3]; inner[] += out[6 * k + 5];
EndFor
Physical Surface(1) = {inner[]};
Physical Surface(2) = {outer[]};
Physical Surface(3) = {40, 41, 42, 43};
Physical Surface(4) = {top[]};
Physical Volume(10) = {volume[]};
