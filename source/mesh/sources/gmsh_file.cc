#include <deal.II/grid/grid_in.h>

#include <topofem/core/input_error.h>
#include <topofem/mesh/mesh_source.h>
#include <topofem/core/input_file.h>

#include <gmsh.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace topofem
{
  using namespace dealii;

  // A gmsh mesh: a .msh file, or a .geo file meshed on the fly through the gmsh
  // API. Physical tags become boundary ids (and material ids). The mesh must
  // consist of quadrilaterals/hexahedra (use recombination in the .geo).
  template <int dim>
  class GmshMesh : public MeshSource<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Gmsh");
      prm.declare_entry("File name", "", Patterns::FileName(),
                        "A .msh (format 4) or .geo file. Relative paths are taken relative to "
                        "the scene file that sets them. For curved boundaries set "
                        "'Curved boundaries' in subsection Mesh.");
      prm.leave_subsection();
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      prm.enter_subsection("Gmsh");
      file = prm.get("File name");
      prm.leave_subsection();
      if (file.empty())
        throw InputError("Gmsh/File name", "Source = gmsh needs a file name");
      if (!is_file(file))
        throw InputError("Gmsh/File name", "mesh file '" + file + "' does not exist");
      const std::string extension = std::filesystem::path(file).extension();
      if (extension != ".msh" && extension != ".geo")
        throw InputError("Gmsh/File name", "'" + file + "' is neither a .msh nor a .geo file");
    }

    void
    create_coarse_mesh(Triangulation<dim> &triangulation) const override
    {
      std::string msh = file;
      if (std::filesystem::path(file).extension() == ".geo")
        msh = mesh_geo_file();
      GridIn<dim> in;
      in.attach_triangulation(triangulation);
      try
        {
          // The stream reader maps unnamed physical tags to boundary ids (the
          // gmsh-API reader of deal.II 9.4 drops them).
          std::ifstream stream(msh);
          in.read_msh(stream);
        }
      catch (const std::exception &e)
        {
          throw InputError("Gmsh/File name", "cannot read mesh '" + msh + "': " + e.what());
        }
      if (msh != file)
        std::filesystem::remove(msh);
      if (!triangulation.all_reference_cells_are_hyper_cube())
        throw InputError("Gmsh/File name",
                         "'" + file + "' contains triangles or tetrahedra; TopoFEM needs "
                         "quadrilaterals/hexahedra (in the .geo: Mesh.RecombineAll = 1; "
                         "Mesh.SubdivisionAlgorithm = 1, and extrude with Recombine in 3D)");
    }

  private:
    // Meshes the .geo into a temporary .msh and returns its name.
    std::string
    mesh_geo_file() const
    {
      const std::string msh = (std::filesystem::temp_directory_path() /
                               ("topofem-" + std::to_string(::getpid()) + "-" +
                                std::filesystem::path(file).stem().string() + ".msh"))
                                .string();
      gmsh::initialize();
      gmsh::option::setNumber("General.Terminal", 0);
      try
        {
          gmsh::open(file);
          gmsh::model::mesh::generate(dim);
          gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
          gmsh::option::setNumber("Mesh.Binary", 0);
          gmsh::write(msh);
        }
      catch (...)
        {
          gmsh::finalize();
          throw InputError("Gmsh/File name", "gmsh could not mesh '" + file + "'");
        }
      gmsh::finalize();
      return msh;
    }

    std::string file;
  };
} // namespace topofem

TOPOFEM_REGISTER_MESH_SOURCE(topofem::GmshMesh, "gmsh",
                             "a gmsh .msh file or a .geo file meshed on the fly; physical tags "
                             "become boundary ids. Parameters in subsection 'Gmsh'.")
