// Full cylinder r < 1, 0 <= z <= 0.25, symmetric about its axis (an O-grid): a
// structured square core of 4 x 4 cells (a node on the axis) and four
// structured sectors of 4 x 2 cells out to the wall, extruded along z in one
// layer of hexahedra; bottom and top meshes match, so the ends can be a periodic
// pair. For a line defect on the axis (prm/cylinder_aster_3d.prm,
// prm/cylinder_spiral_3d.prm): the mesh is invariant under quarter turns and
// reflections about the axis, so the discrete fields of an aster or spiral are too.
// Physical tags (= boundary ids): 1 lateral wall, 2 bottom (z = 0), 3 top
// (z = 0.25); volume 10. Curved boundaries in the scene: "1: cylinder 0 0 1 0 0 0".
R = 1.0; s = 0.4; height = 0.25; around = 5; across = 3; // core half-diagonal, nodes per side / radial line
Point(1) = {0, 0, 0};
For k In {0:3}
  Point(10 + k) = {s * Cos(Pi / 4 + k * Pi / 2), s * Sin(Pi / 4 + k * Pi / 2), 0};
  Point(20 + k) = {R * Cos(Pi / 4 + k * Pi / 2), R * Sin(Pi / 4 + k * Pi / 2), 0};
EndFor
For k In {0:3}
  Line(10 + k) = {10 + k, 10 + (k + 1) % 4};
  Circle(20 + k) = {20 + k, 1, 20 + (k + 1) % 4};
  Line(30 + k) = {10 + k, 20 + k};
EndFor
Transfinite Curve{10, 11, 12, 13, 20, 21, 22, 23} = around;
Transfinite Curve{30, 31, 32, 33} = across;
Curve Loop(1) = {10, 11, 12, 13};
Plane Surface(1) = {1};
Transfinite Surface{1} = {10, 11, 12, 13};
Recombine Surface{1};
For k In {0:3}
  Curve Loop(40 + k) = {30 + k, 20 + k, -(30 + (k + 1) % 4), -(10 + k)};
  Plane Surface(40 + k) = {40 + k};
  Transfinite Surface{40 + k};
  Recombine Surface{40 + k};
EndFor
// One extrusion of the five surfaces (shared sides once). For the core the list
// holds top, volume and its four sides; per sector k then top, volume and the
// sides in the order of its curve loop: radial, outer arc, radial, inner side.
out[] = Extrude {0, 0, height} { Surface{1, 40, 41, 42, 43}; Layers{1}; Recombine; };
top[] = {out[0]}; volume[] = {out[1]}; wall[] = {};
For k In {0:3}
  top[] += out[6 + 6 * k]; volume[] += out[6 + 6 * k + 1]; wall[] += out[6 + 6 * k + 3];
EndFor
Physical Surface(1) = {wall[]};
Physical Surface(2) = {1, 40, 41, 42, 43};
Physical Surface(3) = {top[]};
Physical Volume(10) = {volume[]};
