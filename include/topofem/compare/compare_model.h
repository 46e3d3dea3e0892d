#pragma once
// `set Model = compare`: a meshfree frame (TopoSPAM / OpenFPM particles)
// against a TopoFEM result at the same time: a field-output frame (.pvd,
// .pvtu, .vtu), a scene run first, or a second particle set. The FEM fields
// are evaluated at the particle positions (FemSnapshot: exact for fields of
// the output degree, periodic wrap); each mapped field is reported as
// relative L2 and max differences (up to a constant or a sign where asked),
// the differences are written as difference.vtp and drawn as PNG maps
// (meshfree, FEM, difference; 3D frames on a planar slice) by Debian's
// /usr/bin/python3 + matplotlib. 'Mode = cell statistics' compares two
// vertex-model frames by their cell statistics (cell_statistics.h) and,
// optionally, their cell centres or junctions as shapes after the rigid motion.
#include <deal.II/base/parameter_handler.h>

#include <topofem/core/model.h>

namespace topofem::compare
{
  void
  declare_parameters(dealii::ParameterHandler &prm);

  std::unique_ptr<Model>
  create_model(unsigned int dim);
} // namespace topofem::compare
