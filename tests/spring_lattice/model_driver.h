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

  // `scene`: the body of "subsection Spring lattice" (entries and subsections).
  inline Relaxed
  relax(const std::string &scene, const std::string &label)
  {
    dealii::ParameterHandler prm;
    SpringLatticeModel::declare_parameters(prm);
    prm.parse_input_from_string("subsection Spring lattice\n" + scene + "\nend\n");
    SpringLatticeModel model(3);
    model.parse_parameters(prm);
    Relaxed r;
    r.lattice     = model.build_lattice();
    r.deformation = model.apply_spontaneous_deformation(r.lattice);
    std::vector<double> x = flatten(model.initial_positions(r.lattice));
    SpringEnergy        energy(r.lattice, model.pins_rigid_modes());
    r.result = model.relaxer().minimize(energy, x, model.stopping_rules());
    r.x      = unflatten(x);
    std::cout << label << ": " << r.lattice.n_surface << " nodes per layer, "
              << r.lattice.springs.size() << " springs; " << r.result.iterations << " iterations, "
              << r.result.seconds << " s, energy " << r.result.energy << ", max force "
              << r.result.max_force << " (" << r.result.reason << ")" << std::endl;
    return r;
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
