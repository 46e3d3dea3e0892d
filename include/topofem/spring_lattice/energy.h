#pragma once
// The elastic energy of the lattice, E = sum_s k_s/2 (l_s - l0_s)^2, and its
// exact gradient; the objective the relaxers minimise.
#include <topofem/spring_lattice/lattice.h>

#include <vector>

namespace topofem::spring_lattice
{
  // What a relaxer needs: the energy and its gradient at x (3 n doubles), and
  // the projection that removes rigid-body motion from a direction.
  class Objective
  {
  public:
    virtual ~Objective() = default;

    virtual std::size_t
    size() const = 0;

    // Returns E(x) and writes dE/dx into gradient (same size as x).
    virtual double
    value_and_gradient(const std::vector<double> &x, std::vector<double> &gradient) const = 0;

    // Removes the rigid-body part (3 translations, 3 rotations about the
    // centroid of x) from `direction`; the default keeps it.
    virtual void
    remove_rigid_motion(const std::vector<double> & /*x*/, std::vector<double> & /*direction*/) const
    {}
  };

  class SpringEnergy : public Objective
  {
  public:
    // Copies the springs (stiffness, rest length) of the lattice.
    SpringEnergy(const Lattice &lattice, bool pin_rigid_modes = true);

    std::size_t
    size() const override
    {
      return 3 * n_nodes;
    }

    double
    value_and_gradient(const std::vector<double> &x, std::vector<double> &gradient) const override;

    void
    remove_rigid_motion(const std::vector<double> &x, std::vector<double> &direction) const override;

    // The end nodes of every spring (for relaxers that need the connectivity).
    std::pair<const std::vector<unsigned int> &, const std::vector<unsigned int> &>
    connectivity() const
    {
      return {node_i, node_j};
    }

  private:
    // The springs as flat arrays (structure of arrays) for a tight loop.
    std::vector<unsigned int> node_i, node_j;
    std::vector<double>       stiffness, rest_length;
    const std::size_t         n_nodes;
    const bool                pin_rigid_modes;
  };

  // Largest nodal force |dE/dx_i| of a gradient.
  double
  max_nodal_norm(const std::vector<double> &gradient);

  // Conversions between node positions and the flat vector the relaxers use.
  std::vector<double>
  flatten(const std::vector<Vec3> &positions);
  std::vector<Vec3>
  unflatten(const std::vector<double> &x);

  // Removes the 3 translations and 3 infinitesimal rotations about the centroid
  // of `x` from `v` (an exact L2 projection onto the complement of rigid motions).
  void
  project_out_rigid_motion(const std::vector<double> &x, std::vector<double> &v);

  // The rigid motion (rotation R, translation c) that best maps `from` onto
  // `to` in the least-squares sense (Kabsch); returns R from + c for all points.
  std::vector<Vec3>
  align_rigidly(const std::vector<Vec3> &from, const std::vector<Vec3> &to);
} // namespace topofem::spring_lattice
