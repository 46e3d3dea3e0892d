#include <deal.II/grid/manifold_lib.h>

#include <topofem/core/input_error.h>
#include <topofem/fem/expression.h>
#include <topofem/mesh/mesh.h>

#include <sstream>

namespace topofem
{
  using namespace dealii;

  namespace
  {
    // Manifold ids: curved boundary b gets 100 + b, the interior 99, flat
    // boundary faces in 3D 98.
    constexpr types::manifold_id interior_manifold        = 99;
    constexpr types::manifold_id planar_boundary_manifold = 98;

    // A flat manifold whose normal on a quadrilateral face is the normal of the
    // plane through its vertices. deal.II 9.4's FlatManifold<3> looks for the
    // point in the bilinear face by a Newton iteration without an iteration
    // limit; on a planar cap whose rim follows a curved wall the mapped point
    // lies off that bilinear face, and compute_no_normal_flux_constraints
    // (free slip on the cap) never returns.
    template <int dim>
    class PlanarFaceManifold : public FlatManifold<dim>
    {
    public:
      std::unique_ptr<Manifold<dim>>
      clone() const override
      {
        return std::make_unique<PlanarFaceManifold<dim>>();
      }

      Tensor<1, dim>
      normal_vector(const typename Triangulation<dim>::face_iterator &face, const Point<dim> &p) const override
      {
        if constexpr (dim == 3)
          if (face->n_vertices() == 4)
            {
              const Tensor<1, 3> n =
                cross_product_3d(face->vertex(3) - face->vertex(0), face->vertex(2) - face->vertex(1));
              return n / n.norm();
            }
        return FlatManifold<dim>::normal_vector(face, p);
      }
    };

    std::vector<double>
    parse_numbers(const std::string &entry, const std::string &text)
    {
      std::vector<double> numbers;
      std::istringstream  in(text);
      for (std::string word; in >> word;)
        {
          std::size_t used = 0;
          double      v    = 0;
          try
            {
              v = std::stod(word, &used);
            }
          catch (...)
            {}
          if (used != word.size())
            throw InputError(entry, "'" + word + "' is not a number");
          numbers.push_back(v);
        }
      return numbers;
    }
  } // namespace

  template <int dim>
  void
  set_curved_manifold_ids(Triangulation<dim> &triangulation, const types::manifold_id interior,
                          const std::map<types::boundary_id, types::manifold_id> &curved)
  {
    triangulation.set_all_manifold_ids(interior);
    for (const auto &cell : triangulation.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary() && !curved.count(face->boundary_id()))
          face->set_all_manifold_ids(numbers::flat_manifold_id);
    // Curved faces last, with their edges: an edge shared with a flat boundary
    // face (the rim of a cylinder's cap) lies on the curved surface. (deal.II's
    // set_all_manifold_ids_on_boundary marks 3D edges only when their own
    // boundary id matches, which gmsh meshes leave at 0.)
    for (const auto &cell : triangulation.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary() && curved.count(face->boundary_id()))
          face->set_all_manifold_ids(curved.at(face->boundary_id()));
  }

  template void set_curved_manifold_ids<2>(Triangulation<2> &, types::manifold_id,
                                           const std::map<types::boundary_id, types::manifold_id> &);
  template void set_curved_manifold_ids<3>(Triangulation<3> &, types::manifold_id,
                                           const std::map<types::boundary_id, types::manifold_id> &);

  template <int dim>
  void
  Mesh<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh");
    prm.declare_entry("Source",
                      "box",
                      Patterns::Selection(MeshSourceRegistry<dim>::names_pattern()),
                      "Where the coarse mesh comes from; each source has a subsection of "
                      "its own below." +
                        MeshSourceRegistry<dim>::documentation());
    prm.declare_entry("Initial global refinement",
                      "3",
                      Patterns::Integer(0, 12),
                      "Number of global refinements of the coarse mesh before the first solve.");
    prm.declare_entry("Mapping degree",
                      "0",
                      Patterns::Integer(0, 6),
                      "Polynomial degree of the geometry mapping. 0 chooses the velocity "
                      "degree on domains with curved boundaries and 1 otherwise.");
    prm.declare_entry("Curved boundaries",
                      "",
                      Patterns::Anything(),
                      "Manifolds attached by boundary id, so that refinement follows the true "
                      "geometry: a ';'-separated list of 'id: sphere cx cy [cz]' (circle in 2D, "
                      "sphere in 3D, given by its center) or 'id: cylinder ax ay az px py pz' "
                      "(axis direction and a point on the axis, 3D). The interior follows by "
                      "transfinite interpolation. Built-in curved sources attach theirs "
                      "themselves; use this for gmsh meshes.");
    prm.declare_entry("Periodic boundary pairs",
                      "",
                      Patterns::Anything(),
                      "Pairs of boundaries identified periodically: a ';'-separated list of "
                      "'b1 b2 direction' with direction x, y or z (the coordinate along which "
                      "b2 is the translate of b1), e.g. '0 1 x; 2 3 y'.");
    MeshSourceRegistry<dim>::declare_all_parameters(prm);
    prm.leave_subsection();
  }

  template <int dim>
  void
  Mesh<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh");
    source_name               = prm.get("Source");
    initial_global_refinement = prm.get_integer("Initial global refinement");
    requested_mapping_degree  = prm.get_integer("Mapping degree");

    curved.clear();
    for (const std::string &item : split_list(prm.get("Curved boundaries"), ';'))
      {
        const auto colon = item.find(':');
        if (colon == std::string::npos)
          throw InputError("Mesh/Curved boundaries",
                           "'" + item + "' should read 'id: sphere cx cy [cz]' or 'id: cylinder ...'");
        CurvedBoundary c;
        c.boundary_id = parse_boundary_ids("Mesh/Curved boundaries", item.substr(0, colon)).at(0);
        std::istringstream rest(item.substr(colon + 1));
        rest >> c.kind;
        std::string numbers;
        std::getline(rest, numbers);
        c.data = parse_numbers("Mesh/Curved boundaries", numbers);
        if (c.kind == "sphere" && c.data.size() != dim)
          throw InputError("Mesh/Curved boundaries",
                           "a sphere needs its center (" + std::to_string(dim) + " numbers) in '" +
                             item + "'");
        if (c.kind == "cylinder" && (dim != 3 || c.data.size() != 6))
          throw InputError("Mesh/Curved boundaries",
                           "a cylinder (3D only) needs an axis and a point on it (6 numbers) in '" +
                             item + "'");
        if (c.kind != "sphere" && c.kind != "cylinder")
          throw InputError("Mesh/Curved boundaries",
                           "unknown manifold '" + c.kind + "'; allowed: sphere, cylinder");
        curved.push_back(c);
      }

    periodic.clear();
    for (const std::string &item : split_list(prm.get("Periodic boundary pairs"), ';'))
      {
        std::istringstream in(item);
        std::string        b1, b2, direction;
        in >> b1 >> b2 >> direction;
        const std::string axes = dim == 2 ? "xy" : "xyz";
        if (direction.size() != 1 || axes.find(direction[0]) == std::string::npos)
          throw InputError("Mesh/Periodic boundary pairs",
                           "'" + item + "' should read 'b1 b2 direction' with direction one of " +
                             std::string(dim == 2 ? "x, y" : "x, y, z"));
        periodic.push_back({parse_boundary_ids("Mesh/Periodic boundary pairs", b1).at(0),
                            parse_boundary_ids("Mesh/Periodic boundary pairs", b2).at(0),
                            static_cast<unsigned int>(axes.find(direction[0]))});
      }

    source = MeshSourceRegistry<dim>::create(source_name);
    source->parse_parameters(prm);
    prm.leave_subsection();
  }

  template <int dim>
  void
  Mesh<dim>::attach_curved_boundaries(Triangulation<dim> &triangulation) const
  {
    if (curved.empty())
      return;
    std::map<types::boundary_id, types::manifold_id> ids;
    for (const CurvedBoundary &c : curved)
      ids[c.boundary_id] = 100 + c.boundary_id;
    set_curved_manifold_ids(triangulation, interior_manifold, ids);
    for (const CurvedBoundary &c : curved)
      {
        const types::manifold_id id = 100 + c.boundary_id;
        if (c.kind == "sphere")
          {
            Point<dim> center;
            for (unsigned int d = 0; d < dim; ++d)
              center[d] = c.data[d];
            triangulation.set_manifold(id, SphericalManifold<dim>(center));
          }
        else
          {
            Tensor<1, dim> axis;
            Point<dim>     point;
            for (unsigned int d = 0; d < dim; ++d)
              {
                axis[d]  = c.data[d];
                point[d] = c.data[3 + d];
              }
            if constexpr (dim == 3)
              triangulation.set_manifold(id, CylindricalManifold<dim>(axis, point));
          }
      }
    // In 2D the interior follows the curved boundary by transfinite
    // interpolation (better cells under refinement). In 3D deal.II 9.4's
    // transfinite manifold misplaces new points on extruded gmsh meshes, so the
    // interior stays flat there and the mapping alone follows the boundary.
    if (dim == 2)
      {
        TransfiniteInterpolationManifold<dim> interior;
        interior.initialize(triangulation);
        triangulation.set_manifold(interior_manifold, interior);
      }
  }

  template <int dim>
  void
  Mesh<dim>::create(parallel::distributed::Triangulation<dim> &triangulation) const
  {
    create_coarse(triangulation);
    triangulation.refine_global(initial_global_refinement);
  }

  template <int dim>
  void
  Mesh<dim>::create_coarse(parallel::distributed::Triangulation<dim> &triangulation) const
  {
    source->create_coarse_mesh(triangulation);
    attach_curved_boundaries(triangulation);
    if (dim == 3)
      {
        for (const auto &cell : triangulation.active_cell_iterators())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary() && face->manifold_id() == numbers::flat_manifold_id)
              face->set_manifold_id(planar_boundary_manifold);
        triangulation.set_manifold(planar_boundary_manifold, PlanarFaceManifold<dim>());
      }
    for (const PeriodicPair &pair : periodic)
      {
        std::vector<GridTools::PeriodicFacePair<typename Triangulation<dim>::cell_iterator>> faces;
        GridTools::collect_periodic_faces(triangulation, pair.boundary_1, pair.boundary_2,
                                          pair.direction, faces);
        if (faces.empty())
          throw InputError("Mesh/Periodic boundary pairs",
                           "boundaries " + std::to_string(pair.boundary_1) + " and " +
                             std::to_string(pair.boundary_2) + " have no matching faces");
        triangulation.add_periodicity(faces);
      }
  }

  template <int dim>
  unsigned int
  Mesh<dim>::mapping_degree(const unsigned int fe_degree) const
  {
    if (requested_mapping_degree > 0)
      return requested_mapping_degree;
    return (!curved.empty() || source->has_curved_boundaries()) ? fe_degree : 1;
  }

  template class Mesh<2>;
  template class Mesh<3>;
} // namespace topofem
