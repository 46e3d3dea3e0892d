#pragma once
// The tissue: a closed (or, for single-cell tests, open) polygonal surface
// stored as a CGAL Surface_mesh whose faces are cells and whose vertices are
// cell junctions. Cell and junction data live in property maps, so topology
// edits (T1 transitions through Euler operations, t1.h) keep them attached.
//
// The inner loops (forces, integrators) work on flat arrays: `Network` is a
// compressed copy of the connectivity, rebuilt after every topology change, and
// positions/polarities are copied in and out as std::vector<Vec3> indexed by
// the mesh's vertex and face indices (the mesh never keeps garbage).

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <topofem/vertex_model/vec3.h>

#include <string>
#include <vector>

namespace topofem::vertex_model
{
  using Kernel = CGAL::Simple_cartesian<double>;
  using Point  = Kernel::Point_3;
  using Vector = Kernel::Vector_3;
  using Mesh   = CGAL::Surface_mesh<Point>;

  inline Vec3
  to_vec3(const Point &p)
  {
    return {p.x(), p.y(), p.z()};
  }
  inline Vec3
  to_vec3(const Vector &p)
  {
    return {p.x(), p.y(), p.z()};
  }

  // Connectivity in compressed form. Corners of cell a are
  // [cell_start[a], cell_start[a+1]), counter-clockwise seen from outside
  // (i.e. around the outward normal).
  struct Network
  {
    struct Bond
    {
      unsigned int v0, v1; // junctions at its ends
      int          c0, c1; // cells on either side (-1: none, at the border of an open tissue)
    };

    unsigned int              n_vertices = 0;
    unsigned int              n_cells    = 0;
    std::vector<unsigned int> cell_start;       // size n_cells + 1
    std::vector<unsigned int> corner_vertex;    // junction at each corner
    std::vector<int>          corner_neighbour; // cell across the bond (corner, next corner), or -1
    std::vector<Bond>         bonds;

    unsigned int
    n_sides(const unsigned int cell) const
    {
      return cell_start[cell + 1] - cell_start[cell];
    }
  };

  // Mean of the junctions of cell a (the cell centre of work_function.h).
  inline Vec3
  cell_centre(const Network &network, const std::vector<Vec3> &x, const unsigned int a)
  {
    Vec3 c;
    for (unsigned int k = network.cell_start[a]; k < network.cell_start[a + 1]; ++k)
      c += x[network.corner_vertex[k]];
    return (1.0 / network.n_sides(a)) * c;
  }

  class Tissue
  {
  public:
    Tissue();
    Tissue(const Tissue &other);
    Tissue &
    operator=(const Tissue &other);

    // Builds the mesh from junction positions and cells (lists of junction
    // indices, counter-clockwise seen from outside). Throws std::runtime_error
    // naming the first cell that cannot be added (non-manifold input).
    static Tissue
    from_polygons(const std::vector<Vec3> &points, const std::vector<std::vector<unsigned int>> &cells);

    unsigned int
    n_cells() const
    {
      return mesh.number_of_faces();
    }
    unsigned int
    n_vertices() const
    {
      return mesh.number_of_vertices();
    }
    unsigned int
    n_bonds() const
    {
      return mesh.number_of_edges();
    }
    bool
    is_closed() const;

    Network
    network() const;

    std::vector<Vec3>
    positions() const;
    void
    set_positions(const std::vector<Vec3> &x);
    std::vector<Vec3>
    polarities() const;
    void
    set_polarities(const std::vector<Vec3> &p);

    // Translates the junctions' mean to the origin, scales the mean distance
    // from it to `radius` and puts every junction on that sphere.
    void
    place_on_sphere(double radius);

    // Topological and geometric invariants: for a closed tissue V - E + F = 2;
    // every cell has >= 3 sides; every junction has >= 3 bonds (closed) or >= 2
    // (open); no inverted cell (each cell's vector area points along the
    // outward direction of its centre, closed tissues, or along the first
    // cell's, open ones). Returns an empty string if all hold, else what fails.
    std::string
    check_invariants() const;

    // Removes deleted elements left by Euler operations (indices become
    // contiguous again; property maps follow).
    void
    collect_garbage();

    Mesh mesh;
    // Per-cell and per-junction data; areas, perimeters and forces are filled
    // for output (update_output_properties in vtp_output.h).
    Mesh::Property_map<Mesh::Face_index, Vector>   polarity;
    Mesh::Property_map<Mesh::Face_index, double>   area;
    Mesh::Property_map<Mesh::Face_index, double>   perimeter;
    Mesh::Property_map<Mesh::Vertex_index, Vector> force;
    Mesh::Property_map<Mesh::Vertex_index, Vector> velocity;

  private:
    void
    attach_property_maps();
  };
} // namespace topofem::vertex_model
