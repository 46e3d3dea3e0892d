#pragma once
// Runs the spring-lattice model from scene text without the front end and
// without output files, and gives the tests the relaxed lattice.
#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <topofem/spring_lattice/curvature.h>
#include <topofem/spring_lattice/model.h>

#include <iostream>

namespace lattice_test
{
  using namespace topofem::spring_lattice;

  struct Relaxed
  {
    Lattice                         lattice;
    SpringLatticeModel::Deformation deformation;
    std::vector<Vec3>               x;
    RelaxationResult                result;
  };

  // A model parsed from scene text, its lattice with rest lengths and the initial positions.
  struct Prepared
  {
    std::unique_ptr<SpringLatticeModel> model;
    Lattice                             lattice;
    SpringLatticeModel::Deformation     deformation;
    std::vector<double>                 x0;
  };

  // `scene`: the body of "subsection Spring lattice" (entries and subsections).
  inline Prepared
  prepare(const std::string &scene)
  {
    dealii::ParameterHandler prm;
    SpringLatticeModel::declare_parameters(prm);
    prm.parse_input_from_string("subsection Spring lattice\n" + scene + "\nend\n");
    Prepared p;
    p.model = std::make_unique<SpringLatticeModel>(3);
    p.model->parse_parameters(prm);
    p.lattice     = p.model->build_lattice();
    p.deformation = p.model->apply_spontaneous_deformation(p.lattice);
    p.x0          = flatten(p.model->initial_positions(p.lattice));
    return p;
  }

  inline Relaxed
  relax(const std::string &scene, const std::string &label)
  {
    Prepared p = prepare(scene);
    Relaxed  r;
    r.lattice             = p.lattice;
    r.deformation         = p.deformation;
    std::vector<double> x = p.x0;
    SpringEnergy        energy(r.lattice, p.model->pins_rigid_modes());
    r.result = p.model->relaxer().minimize(energy, x, p.model->stopping_rules());
    r.x      = unflatten(x);
    std::cout << label << ": " << r.lattice.n_surface << " nodes per layer, "
              << r.lattice.springs.size() << " springs; " << r.result.iterations << " iterations, "
              << r.result.seconds << " s, energy " << r.result.energy << ", max force "
              << r.result.max_force << " (" << r.result.reason << ")" << std::endl;
    return r;
  }

  // A thick disk with lp = 1 + r^2/2 that relaxes into a dome (the relaxer
  // tests' sheet); `relaxer` holds entries of subsection Relaxer.
  inline std::string
  dome_scene(const std::string &spacing, const std::string &force_tolerance, const std::string &relaxer)
  {
    return R"(
      subsection Lattice
        set Shape = disk
        set Spacing = )" + spacing + R"(
        set Thickness = 0.1
      end
      subsection Spontaneous deformation
        subsection Principal stretches
          set lp = 1 + 0.5 * r^2
        end
      end
      subsection Initial shape
        set Normal displacement = 0.1 * (1 - r^2)
      end
      subsection Relaxer
        set Force tolerance = )" + force_tolerance + "\n" + relaxer + "\nend";
  }

  // Least-squares sphere through points (algebraic fit |x|^2 = 2 c.x + d): centre and radius.
  inline std::pair<Vec3, double>
  fit_sphere(const std::vector<Vec3> &p)
  {
    // Normal equations of [2x 2y 2z 1] [c; d] = |x|^2.
    dealii::FullMatrix<double> A(4, 4);
    dealii::Vector<double>     b(4), s(4);
    for (const Vec3 &q : p)
      {
        const double row[4] = {2 * q[0], 2 * q[1], 2 * q[2], 1.};
        for (unsigned int i = 0; i < 4; ++i)
          {
            for (unsigned int j = 0; j < 4; ++j)
              A(i, j) += row[i] * row[j];
            b(i) += row[i] * q.norm_square();
          }
      }
    A.gauss_jordan();
    A.vmult(s, b);
    const Vec3 c{{s(0), s(1), s(2)}};
    return {c, std::sqrt(s(3) + c.norm_square())};
  }
} // namespace lattice_test
