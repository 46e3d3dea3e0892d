// An irregular 2D domain: a channel [0,4]x[0,1] with a circular obstacle of
// radius 0.2 at (1, 0.5), all quadrilaterals. Physical tags (= boundary ids):
// 1 inlet (x = 0), 2 outlet (x = 4), 3 walls, 4 obstacle; surface 10.
// Curved boundaries: "4: sphere 1 0.5".
h = 0.12;
Point(1) = {0, 0, 0, h}; Point(2) = {4, 0, 0, h}; Point(3) = {4, 1, 0, h}; Point(4) = {0, 1, 0, h};
Point(5) = {1, 0.5, 0, h / 2};
Point(6) = {1.2, 0.5, 0, h / 2}; Point(7) = {1, 0.7, 0, h / 2};
Point(8) = {0.8, 0.5, 0, h / 2}; Point(9) = {1, 0.3, 0, h / 2};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Circle(5) = {6, 5, 7}; Circle(6) = {7, 5, 8}; Circle(7) = {8, 5, 9}; Circle(8) = {9, 5, 6};
Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};
Physical Curve(1) = {4};
Physical Curve(2) = {2};
Physical Curve(3) = {1, 3};
Physical Curve(4) = {5, 6, 7, 8};
Physical Surface(10) = {1};
Mesh.Algorithm = 6;
Mesh.RecombineAll = 1;
Mesh.SubdivisionAlgorithm = 1;
