// Stress resultants of every shell of a model for post-processing: N, M and Q
// at each element's centre and nodes (in the element's local frame, see
// shell_nfs.hpp) from a solved displacement vector, as a CSV table and as a
// ParaView file of the shells alone.
#pragma once

#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "guideway/elements/shell_nfs.hpp"
#include "guideway/structure/model.hpp"

namespace guideway {

// Resultants of Model::shells, in that order, from the nodal displacements
// (6 per node, Model::nodes order).
std::vector<ShellResultants> model_shell_resultants(const Model& model,
                                                    const Eigen::VectorXd& nodal_displacements);

// One row per shell and point: shell id, node id (0 for the element's centre),
// N_x N_y N_xy [N/m], M_x M_y M_xy [N m/m], Q_x Q_y [N/m], and the element's
// local axes e1, e3 (global components).
void write_shell_resultants_csv(const std::filesystem::path& path, const Model& model,
                                const std::vector<ShellResultants>& resultants);

// The shells alone as a VTK grid: point data "displacement", cell data "N",
// "M", "Q" (centre values, local frame) and "e1", "e3" (the local axes).
void write_shell_resultants_vtu(const std::filesystem::path& path, const Model& model,
                                const Eigen::VectorXd& nodal_displacements,
                                const std::vector<ShellResultants>& resultants);

}  // namespace guideway
