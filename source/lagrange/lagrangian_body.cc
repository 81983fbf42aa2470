#include <deal.II/base/quadrature_lib.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/fe/mapping_q_eulerian.h>

#include <deal.II/grid/grid_tools.h>

#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <shism/ale/interface_traction.h>
#include <shism/ale/mixed_cell_closure.h>
#include <shism/base/function_parameters.h>
#include <shism/base/input_error.h>
#include <shism/base/simulation_failure.h>
#include <shism/lagrange/lagrangian_body.h>
#include <shism/lagrange/q1_geometry.h>
#include <shism/material/fracture_model.h>
#include <shism/mesh/face_orientation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace shism
{
  using namespace dealii;

  template <int dim>
  void
  LagrangianBody<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh");
    MeshBuilder::declare_parameters(prm);
    prm.leave_subsection();
    prm.enter_subsection("Material");
    MaterialRegistry::declare_parameters(prm,
                                         "Model",
                                         "hypoelastic",
                                         "The material model of the body.");
    prm.leave_subsection();
    prm.enter_subsection("Boundary conditions");
    BoundaryConditions<dim>::declare_parameters(prm);
    prm.leave_subsection();
    declare_function(prm,
                     "Initial velocity",
                     dim == 2 ? "0; 0" : "0; 0; 0",
                     "Initial velocity, m/s, of the position (m); t = 0.");
    prm.enter_subsection("Energy deposit");
    prm.declare_entry("Energy",
                      "0",
                      Patterns::Double(0.),
                      "Energy released at t = 0, J (the whole body's: in "
                      "axisymmetry the full ring), spread over the deposit "
                      "cells in proportion to their mass; 0 = none.");
    prm.declare_entry("Distance",
                      "sqrt(x^2+y^2)",
                      Patterns::Anything(),
                      "Distance from the source, a function of the reference "
                      "position x, y[, z] (e.g. x for a line source on the "
                      "axis in axisymmetry), m.");
    prm.declare_entry("Radius",
                      "0",
                      Patterns::Double(0.),
                      "Cells whose centre is closer than this get the energy, "
                      "m; 0 = the innermost layer of cells (a point source "
                      "at every resolution).");
    prm.leave_subsection();
    prm.enter_subsection("Numerics");
    prm.declare_entry("Linear viscosity",
                      "0.06",
                      Patterns::Double(0.),
                      "Linear artificial bulk viscosity coefficient c_l "
                      "(q = rho L (c_q L div v^2 - c_l c div v) in compression), "
                      "dimensionless, >= 0.");
    prm.declare_entry("Quadratic viscosity",
                      "1.5",
                      Patterns::Double(0.),
                      "Quadratic artificial bulk viscosity coefficient c_q, "
                      "dimensionless, >= 0.");
    prm.declare_entry("Hourglass coefficient",
                      "0.1",
                      Patterns::Double(0., 1.),
                      "Flanagan-Belytschko viscous hourglass coefficient kappa, "
                      "dimensionless, in [0, 1].");
    prm.declare_entry("Hourglass stiffness",
                      "0",
                      Patterns::Double(0., 0.5),
                      "Flanagan-Belytschko stiffness hourglass coefficient epsilon "
                      "(resists the accumulated hourglass deformation with a "
                      "modulus epsilon rho c^2), dimensionless, in [0, 0.5]; "
                      "0 = off. Lagrangian bodies only (Mesh motion = lagrangian).");
    prm.declare_entry("Damping",
                      "0",
                      Patterns::Double(0.),
                      "Mass-proportional velocity damping alpha, 1/s, >= 0 "
                      "(dynamic relaxation to a static state); 0 = off.");
    prm.declare_entry("Erosion strain",
                      "0",
                      Patterns::Double(0.),
                      "A cell whose equivalent plastic strain reaches this leaves the "
                      "body (erosion, Johnson & Stryk, Int. J. Impact Eng. 5 (1987) "
                      "411-421): its mass, momentum and energy are booked out (the "
                      "outflow columns of the history) and the faces it exposes join the "
                      "body's contact surfaces; live cells the eroded ones cut off from "
                      "the body's heaviest piece (joined to it by no face) go with them. "
                      "A numerical device for a crushed penetrator, not a material "
                      "property. 0 = off; a Lagrangian body on one MPI rank, without "
                      "hanging nodes.");
    prm.declare_entry("Erosion angle",
                      "0",
                      Patterns::Double(0., 90.),
                      "With erosion (2D): a node of the body's surface that is the corner "
                      "of one cell and whose interior angle has closed below this, in "
                      "degrees, takes that cell along: a spike left by eroded cells that "
                      "neither the body's cells nor a conforming mesh around it (a SHISM "
                      "target) can follow. The angle is that of a corner built at 90 deg "
                      "or more; a corner built sharper has its share (angle x built / "
                      "90 deg). 0 = off.");
    prm.leave_subsection();
    prm.enter_subsection("ALE");
    prm.declare_entry("Mesh motion",
                      "lagrangian",
                      Patterns::Selection("lagrangian|eulerian|ale"),
                      "lagrangian: the mesh moves with the material; "
                      "eulerian: after the Lagrangian step the nodes return to "
                      "their reference positions and the state is remapped "
                      "(flux form, doc/ale.md); ale: the nodes of the "
                      "'Lagrangian boundary ids' stay where the Lagrangian "
                      "step put them, the nodes within 'Band width' of them "
                      "(in the reference configuration) are placed by "
                      "a harmonic map of the reference mesh, the rest are Eulerian. One MPI "
                      "rank so far.");
    prm.declare_entry("Lagrangian boundary ids",
                      "",
                      Patterns::List(Patterns::Integer(0, 255)),
                      "ale: boundaries whose nodes move with the material.");
    prm.declare_entry("Prescribed boundary ids",
                      "",
                      Patterns::List(Patterns::Integer(0, 255)),
                      "ale: boundaries whose nodes are placed at positions "
                      "supplied from outside at each remap: by 'Prescribed "
                      "displacement', or by a module of the scene (the SHISM "
                      "contact surface puts them at their partners on the "
                      "penetrator's surface). Hanging nodes follow their "
                      "masters.");
    declare_function(prm,
                     "Prescribed displacement",
                     dim == 2 ? "0; 0" : "0; 0; 0",
                     "ale: where the nodes of the 'Prescribed boundary ids' "
                     "go at each remap: their displacement from the reference "
                     "position, m, one expression of the reference position "
                     "and t per component.");
    prm.declare_entry("Band width",
                      "0",
                      Patterns::Double(0.),
                      "ale: reference distance from the Lagrangian nodes "
                      "within which nodes are smoothed, m.");
    prm.declare_entry("Remap interval",
                      "1",
                      Patterns::Integer(1),
                      "Steps between remaps.");
    prm.declare_entry("Reconstruction",
                      "limited linear",
                      Patterns::Selection("limited linear|linear|first order"),
                      "Cell reconstruction of the remap: piecewise linear with "
                      "the Barth-Jespersen limiter, unlimited, or constant.");
    prm.declare_entry("Tracking",
                      "prescribed",
                      Patterns::Selection("prescribed|centre of mass"),
                      "How the Eulerian mesh translates: by 'Tracking "
                      "displacement', or with the centre of mass of the "
                      "'Tracked body' (its displacement since t = 0; in "
                      "axisymmetry the axial component only, the axis stays "
                      "on the axis).");
    prm.declare_entry("Tracked body",
                      "",
                      Patterns::Anything(),
                      "Tracking = centre of mass: the body followed (one of "
                      "the scene's 'Bodies'); empty = this body.");
    declare_function(prm,
                     "Tracking displacement",
                     dim == 2 ? "0; 0" : "0; 0; 0",
                     "Displacement of the Eulerian mesh at time t, m (it "
                     "translates bodily: the nodes return to their reference "
                     "positions plus this), one expression of t per component.");
    prm.declare_entry("Chord origin",
                      "",
                      Patterns::Anything(),
                      "A point (x, y[, z], m) of a body with void: the summary "
                      "then gives the material's chords through it along each "
                      "axis (the sum of volume fraction times cell extent over "
                      "the cells the line crosses, for a mesh of axis-aligned "
                      "boxes): e.g. a rod's length on its axis. Empty: none.");
    prm.declare_entry("Minimum volume fraction",
                      "1e-3",
                      Patterns::Double(0., 0.5),
                      "A cell of a body with void whose material fills less "
                      "than this share of it carries no stress (a sliver "
                      "cannot resist the deformation of the whole cell); its "
                      "mass, momentum and energy are kept and remapped.");
    prm.declare_entry("Keep void from the boundary",
                      "true",
                      Patterns::Bool(),
                      "The remap closes a void below 1e-6 of a cell (the "
                      "fluxes' voids inside a body). true: a void that comes "
                      "in through the mesh's boundary (a SHISM target's "
                      "contact surface put back on the rod, away from a "
                      "separating wall) is kept however small; false: a wall "
                      "that separates by less than 1e-6 of a cell per remap "
                      "never opens, and the separation then depends on the "
                      "time step (doc/shism.md, twenty-fourth session).");
    prm.declare_entry("Momentum averaging fraction",
                      "0.1",
                      Patterns::Double(0., 1.),
                      "phi_a: the remap hands a cell's momentum to its nodes "
                      "with a share 1 - phi / phi_a by the cell's mean "
                      "velocity where its material fills less than phi_a of "
                      "it (a light node's velocity stays bounded), by the "
                      "change of the cell's velocity elsewhere. 1: every "
                      "cell holding void, in proportion to its void, a "
                      "smoothing per remap that grows with the remap "
                      "frequency (doc/ale.md); 0.1 keeps it to the slivers "
                      "(0.01 let a sliver invert at 4000 m/s).");
    std::string closures;
    for (const char *name : mixed_cell_closure_names)
      closures += (closures.empty() ? "" : "|") + std::string(name);
    prm.declare_entry("Mixed-cell closure",
                      to_string(MixedCellClosure::equal_strain_in_tension),
                      Patterns::Selection(closures),
                      "How a cell holding material and void shares a volume "
                      "change (include/shism/ale/mixed_cell_closure.h): void "
                      "first (Benson 1992: the void closes before the "
                      "material is compressed and opens before it is "
                      "stretched), or the same except that material in "
                      "tension takes its volume fraction's share of a "
                      "compression, so that its tension does work on its own "
                      "volume (the default; doc/stability.md, the debris "
                      "film).");
    prm.declare_entry("Mixed-cell stress",
                      "mixture",
                      Patterns::Selection("mixture|traction-free interface"),
                      "The stress a cell holding material and void exerts on "
                      "its nodes: mixture, phi s (its material's stress times "
                      "the volume fraction); traction-free interface, phi P s "
                      "P with P = I - n n, n the normal of the interface "
                      "(the gradient of phi at the last remap), so that the "
                      "material exerts no traction across the void "
                      "(include/shism/ale/interface_traction.h; "
                      "doc/ale.md). A cell that was not an interface cell at "
                      "the last remap exerts the mixture stress.");
    prm.declare_entry("Traction-free gap",
                      "0",
                      Patterns::Double(0.),
                      "With Mixed-cell stress = traction-free interface: "
                      "the thickness, m, of a cell's void (taken as a layer "
                      "across it, (1 - phi) times the cell's size) below "
                      "which its interface is not wholly free: the share "
                      "w = min(1, (1 - phi) size / gap) of the traction on "
                      "the interface is taken out. 0 takes all of it out at "
                      "any void (include/shism/ale/interface_traction.h).");
    prm.declare_entry("Mixed-cell relaxation",
                      "reference density",
                      Patterns::Selection("reference density|zero pressure"),
                      "What a mixed cell's compressed material expands to "
                      "before its void opens (mixed_cell_closure.h): its "
                      "reference density, or the density at which it has no "
                      "pressure at its energy (below the reference density "
                      "for heated material: Mie-Grueneisen keeps Gamma rho0 "
                      "e at rho0, which then works on the opening void at no "
                      "cost to the material's volume until its heat is gone; "
                      "test ale_heated_block_void, doc/ale.md).");
    prm.declare_entry("Traction-free closure",
                      "void first",
                      Patterns::Selection("void first|layered"),
                      "With Mixed-cell stress = traction-free interface: how "
                      "its cells share a volume change. void first: as any "
                      "mixed cell (Mixed-cell closure). layered: a layer of "
                      "material beside a layer of void, which stretch alike "
                      "along the interface; the void takes the normal and "
                      "shear strain rates first. The material then takes the "
                      "rate of deformation its exerted stress works on, in "
                      "its volume, deviator and energy (under void first, a "
                      "cell whose void closes while it spreads along the "
                      "interface spends its material's energy on the "
                      "spreading; doc/ale.md).");
    prm.enter_subsection("Material region");
    MaterialRegion<dim>::declare_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
  }

  template <int dim>
  LagrangianBody<dim>::LagrangianBody(const std::string &     name,
                                      const Geometry          geometry_,
                                      ParameterHandler &      prm,
                                      const ParameterContext &context_,
                                      MPI_Comm                communicator_)
    : body_name(name)
    , geometry(geometry_)
    , context(context_)
    , communicator(communicator_)
    , triangulation(communicator_,
                    Triangulation<dim>::limit_level_difference_at_vertices)
    , fe(FE_Q<dim>(1), dim)
    , dof_handler(triangulation)
  {
    prm.enter_subsection("Mesh");
    mesh_builder.parse_parameters(prm, {context.file, context.section + "/Mesh"});
    prm.leave_subsection();
    prm.enter_subsection("Material");
    material = MaterialRegistry::create(prm,
                                        "Model",
                                        {context.file,
                                         context.section + "/Material"});
    prm.leave_subsection();
    prm.enter_subsection("Boundary conditions");
    boundary_conditions.parse_parameters(
      prm, {context.file, context.section + "/Boundary conditions"});
    prm.leave_subsection();
    initial_velocity =
      parse_function<dim>(prm, "Initial velocity", dim, context);
    {
      const auto components =
        Utilities::split_string_list(prm.get("Initial velocity"), ';');
      initial_velocity_is_set =
        std::any_of(components.begin(), components.end(), [](const std::string &c) {
          return c != "0";
        });
    }
    prm.enter_subsection("Energy deposit");
    deposit_energy = prm.get_double("Energy");
    deposit_radius = prm.get_double("Radius");
    if (deposit_energy > 0.)
      {
        deposit_distance = std::make_unique<FunctionParser<dim>>(1);
        try
          {
            deposit_distance->initialize(dim == 2 ? "x,y" : "x,y,z",
                                         prm.get("Distance"),
                                         {{"pi", M_PI}});
          }
        catch (const ExceptionBase &)
          {
            throw InputError::for_entry(context.file,
                                        context.section + "/Energy deposit",
                                        "Distance",
                                        "cannot parse '" + prm.get("Distance") + "'",
                                        "a function of x, y[, z]");
          }
      }
    prm.leave_subsection();
    prm.enter_subsection("Numerics");
    linear_viscosity      = prm.get_double("Linear viscosity");
    quadratic_viscosity   = prm.get_double("Quadratic viscosity");
    hourglass_coefficient = prm.get_double("Hourglass coefficient");
    hourglass_stiffness   = prm.get_double("Hourglass stiffness");
    damping               = prm.get_double("Damping");
    erosion_strain        = prm.get_double("Erosion strain");
    erosion_angle         = prm.get_double("Erosion angle") * M_PI / 180.;
    prm.leave_subsection();
    prm.enter_subsection("ALE");
    eulerian       = prm.get("Mesh motion") != "lagrangian";
    smoothed_band  = prm.get("Mesh motion") == "ale";
    lagrangian_ids = parse_id_list(prm.get("Lagrangian boundary ids"),
                                   "Lagrangian boundary ids",
                                   {context.file, context.section + "/ALE"});
    prescribed_ids = parse_id_list(prm.get("Prescribed boundary ids"),
                                   "Prescribed boundary ids",
                                   {context.file, context.section + "/ALE"});
    band_width       = prm.get_double("Band width");
    remap_interval = prm.get_integer("Remap interval");
    const std::string reconstruction = prm.get("Reconstruction");
    remap_reconstruction =
      reconstruction == "linear"      ? CellRemap<dim>::Reconstruction::linear :
      reconstruction == "first order" ? CellRemap<dim>::Reconstruction::first_order :
                                        CellRemap<dim>::Reconstruction::limited_linear;
    const ParameterContext ale_context{context.file, context.section + "/ALE"};
    tracking_displacement = parse_function<dim>(prm, "Tracking displacement", dim, ale_context);
    prescribed_displacement =
      parse_function<dim>(prm, "Prescribed displacement", dim, ale_context);
    if (prm.get("Tracking") == "centre of mass")
      tracked_body = prm.get("Tracked body").empty() ? body_name : prm.get("Tracked body");
    if (!prescribed_ids.empty() && !smoothed_band)
      throw InputError::for_entry(context.file,
                                  context.section + "/ALE",
                                  "Prescribed boundary ids",
                                  "prescribed nodes need a smoothed band between "
                                  "them and the Eulerian nodes",
                                  "empty, or Mesh motion = ale");
    for (const unsigned int id : prescribed_ids)
      if (std::count(lagrangian_ids.begin(), lagrangian_ids.end(), id))
        throw InputError::for_entry(context.file,
                                    context.section + "/ALE",
                                    "Prescribed boundary ids",
                                    "boundary id " + std::to_string(id) +
                                      " is also a Lagrangian boundary id",
                                    "ids that are not in 'Lagrangian boundary ids'");
    prm.enter_subsection("Material region");
    material_region.parse_parameters(prm,
                                     {context.file, context.section + "/ALE/Material region"});
    prm.leave_subsection();
    has_void = !material_region.fills_everything();
    minimum_volume_fraction     = prm.get_double("Minimum volume fraction");
    momentum_averaging_fraction = prm.get_double("Momentum averaging fraction");
    keep_boundary_void          = prm.get_bool("Keep void from the boundary");
    mixed_cell_closure          = mixed_cell_closure_from_string(prm.get("Mixed-cell closure"));
    traction_free_interface     = prm.get("Mixed-cell stress") == "traction-free interface";
    traction_free_gap           = prm.get_double("Traction-free gap");
    relax_to_zero_pressure      = prm.get("Mixed-cell relaxation") == "zero pressure";
    layered_interface           = prm.get("Traction-free closure") == "layered";
    // entries that only a traction-free interface gives a meaning to
    auto require_traction_free = [&](const bool        set,
                                     const std::string &entry,
                                     const std::string &what,
                                     const std::string &otherwise) {
      if (set && !traction_free_interface)
        throw InputError::for_entry(context.file,
                                    context.section + "/ALE",
                                    entry,
                                    what + ", and 'Mixed-cell stress' is '" +
                                      prm.get("Mixed-cell stress") + "'",
                                    otherwise + ", or Mixed-cell stress = traction-free interface");
    };
    require_traction_free(traction_free_gap > 0.,
                          "Traction-free gap",
                          "a gap only phases the traction-free interface in",
                          "0");
    require_traction_free(layered_interface,
                          "Traction-free closure",
                          "the layered closure is that of a traction-free interface",
                          "void first");
    if (const std::string origin = prm.get("Chord origin"); !origin.empty())
      {
        const auto parts = Utilities::split_string_list(origin, ',');
        bool       good  = parts.size() == dim;
        Point<dim> p;
        for (unsigned int d = 0; good && d < dim; ++d)
          {
            char *end = nullptr;
            p[d]      = std::strtod(parts[d].c_str(), &end);
            good      = end != parts[d].c_str() && *end == '\0';
          }
        if (!good)
          throw InputError::for_entry(context.file,
                                      context.section + "/ALE",
                                      "Chord origin",
                                      "cannot read '" + origin + "' as a point",
                                      std::to_string(dim) + " numbers separated by ',', or empty");
        chord_origin = p;
      }
    prm.leave_subsection();
    if (has_void && !eulerian)
      throw InputError::for_entry(context.file,
                                  context.section + "/ALE/Material region",
                                  "Shape",
                                  "a body with void needs a remapped mesh",
                                  "everywhere (no void) with Mesh motion = lagrangian, "
                                  "or any shape with Mesh motion = eulerian");
    if (eulerian && Utilities::MPI::n_mpi_processes(communicator) > 1)
      throw InputError::for_entry(context.file,
                                  context.section + "/ALE",
                                  "Mesh motion",
                                  "the Eulerian remap runs on one MPI rank so far",
                                  "lagrangian, or eulerian on one rank");
    if (hourglass_stiffness > 0. && eulerian)
      throw InputError::for_entry(context.file,
                                  context.section + "/Numerics",
                                  "Hourglass stiffness",
                                  "the stiffness form keeps a state per cell that the "
                                  "remap does not carry",
                                  "0 for a body with Mesh motion = eulerian or ale; up to 0.5 "
                                  "for a Lagrangian body");
    check_erosion();
  }

  template <int dim>
  template <bool axisymmetric>
  inline void
  LagrangianBody<dim>::compute_geometry(const double (&x)[n_vertices][dim],
                                        CellGeometry<dim> &g) const
  {
    if constexpr (dim == 3)
      compute_hexahedron_geometry(x, g);
    else if constexpr (axisymmetric)
      compute_axisymmetric_geometry(x, g);
    else
      compute_plane_geometry(x, g);
  }

  template <int dim>
  inline void
  LagrangianBody<dim>::gather(const unsigned int c,
                              const VectorType & vec,
                              double (&out)[n_vertices][dim]) const
  {
    const unsigned int *dofs = &cell_dofs[c * n_vertices * dim];
    const double *      data = vec.begin();
    for (unsigned int v = 0; v < n_vertices; ++v)
      for (unsigned int d = 0; d < dim; ++d)
        out[v][d] = data[dofs[v * dim + d]];
  }

  template <int dim>
  Point<dim>
  LagrangianBody<dim>::cell_centre(const unsigned int c) const
  {
    double x[n_vertices][dim];
    gather(c, position, x);
    Point<dim> centre;
    for (unsigned int k = 0; k < n_vertices; ++k)
      for (unsigned int d = 0; d < dim; ++d)
        centre[d] += x[k][d] / n_vertices;
    return centre;
  }

  template <int dim>
  double
  LagrangianBody<dim>::scaled_jacobian(const unsigned int c, const VectorType &x) const
  {
    double corners[n_vertices][dim];
    gather(c, x, corners);
    if constexpr (dim == 2)
      return q1::min_scaled_jacobian_2d(corners);
    else
      return q1::min_scaled_jacobian_3d(corners);
  }

  template <int dim>
  const std::vector<Tensor<1, dim>> &
  LagrangianBody<dim>::interface_normals() const
  {
    static const std::vector<Tensor<1, dim>> none;
    return traction_free_interface && cell_remap ? cell_remap->volume_fraction_gradient() : none;
  }

  template <int dim>
  unsigned int
  LagrangianBody<dim>::history_index(const std::string &name) const
  {
    const auto names = material->history_names();
    return std::find(names.begin(), names.end(), name) - names.begin();
  }

  template <int dim>
  void
  LagrangianBody<dim>::setup(const unsigned int extra_global_refinement)
  {
    mesh_builder.build(triangulation, extra_global_refinement, coarse_mesh);
    {
      // the boundary ids of the whole mesh, not only of this rank's part
      const auto ids = Utilities::MPI::compute_set_union(
        triangulation.get_boundary_ids(), communicator);
      boundary_conditions.check_ids(
        std::set<types::boundary_id>(ids.begin(), ids.end()));
    }
    dof_handler.distribute_dofs(fe);

    IndexSet relevant;
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
    hanging_node_constraints.clear();
    hanging_node_constraints.reinit(relevant);
    DoFTools::make_hanging_node_constraints(dof_handler,
                                            hanging_node_constraints);
    hanging_node_constraints.close();

    for (VectorType *v : {&reference_position,
                          &position,
                          &velocity,
                          &force,
                          &mass,
                          &external_force})
      v->reinit(dof_handler.locally_owned_dofs(), relevant, communicator);
    const auto &partitioner = *velocity.get_partitioner();
    const unsigned int n_owned = partitioner.locally_owned_size();
    n_local_entries            = n_owned + partitioner.n_ghost_indices();

    // reference positions of every locally relevant dof
    const std::vector<Point<dim>> vertices = triangulation.get_vertices();
    std::vector<types::global_dof_index> dof_indices(fe.n_dofs_per_cell());
    cell_dofs.clear();
    cell_active_index.clear();
    cell_reference_centre.clear();
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned() || cell->is_ghost())
        {
          cell->get_dof_indices(dof_indices);
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            {
              // Q1: the base element's dof index is the vertex number
              const auto [component, vertex] = fe.system_to_component_index(i);
              reference_position.local_element(
                partitioner.global_to_local(dof_indices[i])) =
                cell->vertex(vertex)[component];
            }
          if (cell->is_locally_owned())
            {
              for (unsigned int v = 0; v < n_vertices; ++v)
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    const unsigned int i = fe.component_to_system_index(d, v);
                    cell_dofs.push_back(
                      partitioner.global_to_local(dof_indices[i]));
                  }
              cell_active_index.push_back(cell->active_cell_index());
              cell_reference_centre.push_back(cell->center());
            }
        }
    // owned entries are set; this also marks the ghost entries as valid so
    // that copies of the vector include them
    reference_position.update_ghost_values();
    position = reference_position;
    const unsigned int n_cells = cell_active_index.size();

    // hanging-node constraints as flat lists (locally relevant)
    constrained_dofs.clear();
    for (const auto &line : hanging_node_constraints.get_lines())
      {
        ConstrainedDof c;
        c.dof = partitioner.global_to_local(line.index);
        for (const auto &[master, weight] : line.entries)
          c.masters.emplace_back(partitioner.global_to_local(master), weight);
        constrained_dofs.push_back(std::move(c));
      }
    is_constrained.assign(n_owned, 0);
    dof_component.assign(n_owned, 0);
    for (unsigned int c = 0; c < cell_active_index.size(); ++c)
      for (unsigned int k = 0; k < n_vertices * dim; ++k)
        if (cell_dofs[c * n_vertices * dim + k] < n_owned)
          dof_component[cell_dofs[c * n_vertices * dim + k]] = k % dim;
    for (const auto &c : constrained_dofs)
      if (c.dof < n_owned)
        is_constrained[c.dof] = 1;

    // cell state: reference volume, mass, density
    const auto history_names = material->history_names();
    state.n_history = history_names.size();
    state.resize(n_cells);
    corner_mass_fractions.resize(n_cells);
    failed_history = history_index("failed");
    if (has_void)
      {
        state.volume_fraction.assign(n_cells, 1.);
        kinematics.empty.assign(n_cells, 0);
      }
    corner_force.assign(n_cells * n_vertices * dim, 0.);
    hourglass_corner_force.assign(hourglass_control() ? n_cells * n_vertices * dim : 0, 0.);
    hourglass_stress.assign(
      hourglass_stiffness > 0. ? n_cells * HourglassModes<dim>::n_modes * dim : 0, 0.);
    velocity_before_kick.reinit(velocity);
    kinematics.resize(n_cells);
    characteristic_length.assign(n_cells, 0.);
    end_geometry.resize(n_cells);
    const bool axisymmetric = geometry == Geometry::axisymmetric;
    const double rho0       = material->reference_density();
    mass                    = 0.;
    for (unsigned int c = 0; c < n_cells; ++c)
      {
        double x[n_vertices][dim];
        gather(c, position, x);
        CellGeometry<dim> g;
        if (axisymmetric)
          compute_geometry<true>(x, g);
        else
          compute_geometry<false>(x, g);
        if (!(g.min_corner_jacobian > 0.))
          throw InputError::for_entry(
            context.file,
            context.section + "/Mesh",
            "Arguments",
            "the mesh has an inverted or degenerate cell near " +
              Utilities::to_string(cell_reference_centre[c][0]) + ", " +
              Utilities::to_string(cell_reference_centre[c][1]),
            "a mesh of valid (positively oriented) cells");
        if (axisymmetric)
          for (unsigned int v = 0; v < n_vertices; ++v)
            if (x[v][0] < -1e-12 * std::abs(x[v][1]) - 1e-300)
              throw InputError::for_entry(
                context.file,
                context.section + "/Mesh",
                "Arguments",
                "an axisymmetric mesh has a vertex at r = " +
                  Utilities::to_string(x[v][0]) + " < 0",
                "a mesh in r >= 0 (x = r, y = z)");
        state.volume[c]  = g.volume;
        state.density[c] = rho0;
        state.mass[c]    = rho0 * g.volume;
        if (has_void)
          {
            // the material's share by sub-cell integration; the void's
            // density is a placeholder the material never sees
            std::array<Point<dim>, n_vertices> vertices;
            for (unsigned int k = 0; k < n_vertices; ++k)
              for (unsigned int d = 0; d < dim; ++d)
                vertices[k][d] = x[k][d];
            state.volume_fraction[c] = material_region.volume_fraction(vertices, axisymmetric);
            state.mass[c] *= state.volume_fraction[c];
          }
        const auto w     = lumped_mass_fractions<dim>(x, axisymmetric);
        corner_mass_fractions[c] = w;
        for (unsigned int v = 0; v < n_vertices; ++v)
          for (unsigned int d = 0; d < dim; ++d)
            mass.local_element(cell_dofs[(c * n_vertices + v) * dim + d]) +=
              state.mass[c] * w[v];
      }
    condense_and_compress(mass);
    full_node_mass = Utilities::MPI::max(mass.linfty_norm(), communicator);
    inverse_mass.assign(n_owned, 0.);
    for (unsigned int i = 0; i < n_owned; ++i)
      if (!is_constrained[i] && mass.local_element(i) > 0.)
        inverse_mass[i] = 1. / mass.local_element(i);
    if (deposit_energy > 0.)
      deposit_initial_energy();
    material->initialize(state);
    setup_erosion();
    if (eulerian)
      {
        remap_topology = RemapTopology<dim>::build(dof_handler, partitioner);
        initial_cell_mass = state.mass;
        cell_remap     = std::make_unique<CellRemap<dim>>(remap_topology, axisymmetric);
        cell_remap->book_separately(prescribed_ids);
        cell_remap->keep_void_from_boundary(keep_boundary_void);
        steps_since_remap = 0;
      }

    // boundary lists
    zero_velocity_dofs.clear();
    prescribed_dofs.clear();
    pressure_faces.clear();
    std::map<types::global_dof_index, unsigned int> owned_bc_dofs;
    {
      std::vector<bool> taken(n_owned, false);
      velocity_is_set.assign(n_owned, 0);
      // Velocity conditions on every owned dof of a boundary face of an
      // owned or ghost cell (an owned dof may sit on a face of a ghost
      // cell only); pressure faces of owned cells.
      unsigned int      cell_counter = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned() && !cell->is_ghost())
            continue;
          const bool         owned = cell->is_locally_owned();
          const unsigned int c     = owned ? cell_counter++ : 0;
          cell->get_dof_indices(dof_indices);
          for (const unsigned int f : cell->face_indices())
            {
              if (!cell->face(f)->at_boundary())
                continue;
              const types::boundary_id id = cell->face(f)->boundary_id();
              const auto &bc             = boundary_conditions;
              const bool  fixed          = bc.fixed.count(id) > 0;
              const bool  symmetric      = bc.symmetry.count(id) > 0;
              const bool  prescribed     = bc.prescribed_velocity.count(id) > 0;
              if (owned && bc.pressure.count(id))
                {
                  PressureFace pf;
                  pf.cell = c;
                  for (unsigned int k = 0; k < n_vertices / 2; ++k)
                    pf.vertices[k] =
                      GeometryInfo<dim>::face_to_cell_vertices(f, k);
                  pf.reference_centre = cell->face(f)->center();
                  pressure_faces.push_back(pf);
                }
              if (!fixed && !symmetric && !prescribed)
                continue;
              unsigned int normal_component = dim;
              if (symmetric)
                {
                  // a face normal to axis d has all its vertices at equal x_d
                  for (unsigned int d = 0; d < dim; ++d)
                    {
                      bool flat = true;
                      for (unsigned int k = 1; k < n_vertices / 2; ++k)
                        flat = flat &&
                               std::abs(cell->face(f)->vertex(k)[d] -
                                        cell->face(f)->vertex(0)[d]) <=
                                 1e-10 * cell->face(f)->diameter();
                      if (flat)
                        normal_component = d;
                    }
                  if (normal_component == dim)
                    throw InputError::for_entry(
                      context.file,
                      context.section + "/Boundary conditions",
                      "Symmetry boundary ids",
                      "boundary id " + std::to_string(id) +
                        " has a face that is not normal to a coordinate axis",
                      "ids of boundaries that are planes x_d = const");
                }
              for (unsigned int k = 0; k < n_vertices / 2; ++k)
                {
                  const unsigned int v =
                    GeometryInfo<dim>::face_to_cell_vertices(f, k);
                  for (unsigned int d = 0; d < dim; ++d)
                    {
                      const unsigned int local = partitioner.global_to_local(
                        dof_indices[fe.component_to_system_index(d, v)]);
                      if (local >= n_owned || is_constrained[local] ||
                          taken[local])
                        continue;
                      if (fixed)
                        zero_velocity_dofs.push_back(local);
                      else if (prescribed)
                        prescribed_dofs.push_back(
                          {local, d, cell->vertex(v)});
                      else if (d == normal_component)
                        zero_velocity_dofs.push_back(local);
                      else
                        continue;
                      taken[local] = true;
                      velocity_is_set[local] = 1;
                    }
                }
            }
        }
    }

    if (smoothed_band)
      setup_smoothing_band();

    // initial velocity at every locally relevant dof
    {
      Vector<double> value(dim);
      initial_velocity->set_time(0.);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() || cell->is_ghost())
          {
            cell->get_dof_indices(dof_indices);
            for (unsigned int v = 0; v < n_vertices; ++v)
              {
                if (uniform_initial_velocity)
                  for (unsigned int d = 0; d < dim; ++d)
                    value[d] = (*uniform_initial_velocity)[d];
                else
                  initial_velocity->vector_value(cell->vertex(v), value);
                for (unsigned int d = 0; d < dim; ++d)
                  if (!std::isfinite(value[d]))
                    throw InputError::for_entry(
                      context.file,
                      context.section,
                      "Initial velocity",
                      "component " + std::to_string(d) + " is " +
                        Utilities::to_string(value[d]) + " at x = (" +
                        Utilities::to_string(cell->vertex(v)[0]) + ", " +
                        Utilities::to_string(cell->vertex(v)[1]) + ")",
                      "finite values everywhere in the body");
                for (unsigned int d = 0; d < dim; ++d)
                  velocity.local_element(partitioner.global_to_local(
                    dof_indices[fe.component_to_system_index(d, v)])) =
                    value[d];
              }
          }
      kick(0., 0.); // applies the boundary conditions at t = 0
      if (has_void)
        extend_velocity_into_void();
      drift_velocity = velocity;
      contact_velocity_change.reinit(velocity);
    }

    // initial forces and time step; the rate of deformation of the initial
    // velocity enters the viscous part of the first stable step
    hourglass_work = viscous_work = damping_work = external_work =
      contact_work = remap_dissipation = outflow_energy = outflow_mass = 0.;
    prescribed_outflow_mass = 0.;
    if (axisymmetric)
      {
        compute_kinematics<true>(0.);
        compute_forces<true>(0., true);
      }
    else
      {
        compute_kinematics<false>(0.);
        compute_forces<false>(0., true);
      }
  }

  template <int dim>
  void
  LagrangianBody<dim>::deposit_initial_energy()
  {
    std::vector<double> distance(state.size());
    double              nearest = std::numeric_limits<double>::infinity();
    for (unsigned int c = 0; c < state.size(); ++c)
      {
        distance[c] = deposit_distance->value(cell_reference_centre[c]);
        nearest     = std::min(nearest, distance[c]);
      }
    nearest = Utilities::MPI::min(nearest, communicator);
    // the innermost layer: cells at the smallest centre distance (to a
    // relative tolerance, cells of one layer differ by round-off)
    const double limit =
      deposit_radius > 0. ? deposit_radius : nearest + 1e-9 * std::abs(nearest) + 1e-300;
    double mass_in = 0.;
    for (unsigned int c = 0; c < state.size(); ++c)
      if (distance[c] <= limit)
        mass_in += state.mass[c];
    mass_in = Utilities::MPI::sum(mass_in, communicator);
    if (!(mass_in > 0.))
      throw InputError::for_entry(context.file,
                                  context.section + "/Energy deposit",
                                  "Radius",
                                  "no cell centre lies within the radius",
                                  "a radius that holds at least one cell "
                                  "centre, or 0");
    for (unsigned int c = 0; c < state.size(); ++c)
      if (distance[c] <= limit)
        state.specific_internal_energy[c] += deposit_energy / mass_in;
  }

  template <int dim>
  void
  LagrangianBody<dim>::distribute_constraints(VectorType &vec) const
  {
    double *data = vec.begin();
    for (const auto &c : constrained_dofs)
      {
        double value = 0.;
        for (const auto &[master, weight] : c.masters)
          value += weight * data[master];
        data[c.dof] = value;
      }
  }

  template <int dim>
  void
  LagrangianBody<dim>::condense_and_compress(VectorType &vec) const
  {
    double *data = vec.begin();
    for (const auto &c : constrained_dofs)
      {
        for (const auto &[master, weight] : c.masters)
          data[master] += weight * data[c.dof];
        data[c.dof] = 0.;
      }
    vec.compress(VectorOperation::add);
  }

  template <int dim>
  void
  LagrangianBody<dim>::book_corner_work(const double      h,
                                        const VectorType &v_before,
                                        const VectorType &v_after)
  {
    // The work of each cell's corner forces on its nodes over the kick,
    // with the kick's mean nodal velocity, is the cell's energy change
    // (Caramana, Burton, Shashkov & Whalen, JCP 146, 1998): kinetic plus
    // internal energy is then conserved to round-off.
    const bool hourglass = hourglass_control();
    for (unsigned int c = 0; c < state.size(); ++c)
      {
        // void has no corner forces (compute_forces): no work to book
        if (has_void && !(state.mass[c] > 0.))
          continue;
        double vb[n_vertices][dim], va[n_vertices][dim];
        gather(c, v_before, vb);
        gather(c, v_after, va);
        const double *corner = &corner_force[c * n_vertices * dim];
        const double *hg     = &hourglass_corner_force[hourglass ? c * n_vertices * dim : 0];
        double        work = 0., hourglass_power = 0.;
        for (unsigned int k = 0; k < n_vertices; ++k)
          for (unsigned int i = 0; i < dim; ++i)
            {
              const double v_mean = 0.5 * (vb[k][i] + va[k][i]);
              work += corner[k * dim + i] * v_mean;
              if (hourglass)
                hourglass_power += hg[k * dim + i] * v_mean;
            }
        if (state.mass[c] > 0.) // void: no force, no work
          state.specific_internal_energy[c] -= h * work / state.mass[c];
        hourglass_work -= h * hourglass_power;
      }
  }

  template <int dim>
  void
  LagrangianBody<dim>::kick(const double h, const double t_bc)
  {
    velocity_before_kick = velocity;
    const unsigned int n_owned = inverse_mass.size();
    double *           v       = velocity.begin();
    const double *     f       = force.begin();
    const double *     m       = mass.begin();
    const double       alpha   = damping;
    const bool         loaded  = !boundary_conditions.pressure.empty();
    const double *     fe_ext  = external_force.begin();
    for (unsigned int i = 0; i < n_owned; ++i)
      {
        if (is_constrained[i] || velocity_is_set[i])
          continue;
        const double vb = v[i];
        const double va = (vb + h * f[i] * inverse_mass[i]) / (1. + alpha * h);
        if (alpha > 0.)
          damping_work += alpha * m[i] * va * 0.5 * (va + vb) * h;
        if (loaded)
          external_work += fe_ext[i] * 0.5 * (va + vb) * h;
        v[i] = va;
      }
    // Dofs whose velocity is set: the reaction R = M (v_a - v_b) / h - f
    // does the work R (v_a + v_b) / 2 h (zero on a fixed dof).
    auto set_velocity = [&](const unsigned int i, const double va) {
      const double vb = v[i];
      external_work += 0.5 * m[i] * (va * va - vb * vb) -
                       (f[i] - (loaded ? fe_ext[i] : 0.)) * 0.5 * (va + vb) * h;
      support_impulse[dof_component[i]] += m[i] * (va - vb) - f[i] * h;
      v[i] = va;
    };
    for (const unsigned int i : zero_velocity_dofs)
      set_velocity(i, frame_velocity[dof_component[i]]);
    if (!prescribed_dofs.empty())
      {
        boundary_conditions.velocity_function->set_time(t_bc);
        for (const auto &p : prescribed_dofs)
          set_velocity(p.dof,
                       boundary_conditions.velocity_function->value(
                         p.reference_position, p.component));
      }
    velocity.update_ghost_values();
    distribute_constraints(velocity);
    book_corner_work(h, velocity_before_kick, velocity);
  }

  template <int dim>
  void
  LagrangianBody<dim>::drift(const double dt)
  {
    double *      x = position.begin();
    const double *v = velocity.begin();
    for (unsigned int i = 0; i < n_local_entries; ++i)
      x[i] += dt * v[i];
  }

  template <int dim>
  template <bool axisymmetric>
  void
  LagrangianBody<dim>::compute_kinematics(const double dt)
  {
    const unsigned int n_cells           = state.size();
    const double       reference_density = material->reference_density();
    kinematics.dt                        = dt;
    const std::vector<Tensor<1, dim>> &interface_gradient = interface_normals();
    for (unsigned int c = 0; c < n_cells; ++c)
      {
        // Pure void stays void whatever its cell does
        // (material_volume_after_step with no material and no mass), and
        // carries nothing: its geometry is the remap's business (most of a
        // SHISM target's cells are void). Its volume is set there.
        if (has_void && !(state.mass[c] > 0.) && state.volume_fraction[c] == 0.)
          {
            kinematics.empty[c] = 1;
            continue;
          }
        double x[n_vertices][dim], v[n_vertices][dim], xm[n_vertices][dim];
        gather(c, position, x);
        gather(c, velocity, v);
        for (unsigned int k = 0; k < n_vertices; ++k)
          for (unsigned int d = 0; d < dim; ++d)
            xm[k][d] = x[k][d] - 0.5 * dt * v[k][d];

        CellGeometry<dim> &g = end_geometry[c];
        compute_geometry<axisymmetric>(x, g);
        // An empty cell (void, or eroded) carries nothing: its shape
        // matters only to the swept faces of the remap, which stops the run
        // if material would enter it inverted. (A SHISM target's void cell at
        // the rod's tip folds when the tip is crushed after breakout.)
        const bool empty = !(state.mass[c] > 0.);
        if (!(g.min_corner_jacobian > 0.) && !empty)
          {
            fail("inverted cell (corner Jacobian " +
                   Utilities::to_string(g.min_corner_jacobian) + ")",
                 cell_centre(c),
                 "reference centre " +
                   Utilities::to_string(cell_reference_centre[c][0]) + ", " +
                   Utilities::to_string(cell_reference_centre[c][1]) + "; mass " +
                   Utilities::to_string(state.mass[c]) + " kg" +
                   (has_void ? ", volume fraction " +
                                 Utilities::to_string(state.volume_fraction[c]) :
                               std::string()));
          }
        // the rates at the middle of the step (a cell without mass, void
        // or eroded, carries no stress, q or force: it needs none)
        CellGeometry<dim> gm;
        if (!empty)
          {
            compute_geometry<axisymmetric>(xm, gm);
            double L[dim][dim] = {};
            for (unsigned int k = 0; k < n_vertices; ++k)
              for (unsigned int i = 0; i < dim; ++i)
                for (unsigned int j = 0; j < dim; ++j)
                  L[i][j] += v[k][i] * gm.grad[k][j];
            SymmetricTensor<2, 3> &D = kinematics.rate_of_deformation[c];
            Tensor<1, 3> &         w = kinematics.spin[c];
            D = SymmetricTensor<2, 3>();
            w = Tensor<1, 3>();
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = i; j < dim; ++j)
                D[i][j] = 0.5 * (L[i][j] + L[j][i]);
            if constexpr (axisymmetric)
              {
                double hoop = 0.;
                for (unsigned int k = 0; k < n_vertices; ++k)
                  hoop += gm.hoop[k] * v[k][0];
                D[2][2] = hoop;
              }
            w[2] = 0.5 * (L[1][0] - L[0][1]);
            if constexpr (dim == 3)
              {
                w[0] = 0.5 * (L[2][1] - L[1][2]);
                w[1] = 0.5 * (L[0][2] - L[2][0]);
              }
          }
        if (has_void)
          {
            // how the material and the void share the volume change
            // (mixed_cell_closure.h)
            double &     phi    = state.volume_fraction[c];
            const double failed = failed_history < state.n_history ?
                                    state.history_of(c)[failed_history] :
                                    0.;
            // (the density the material relaxes to before void opens
            // matters only where there is void, or will be)
            const bool   holds_void = phi < 1. || has_failed(failed);
            const double relaxed_density =
              holds_void && relax_to_zero_pressure ?
                material->zero_pressure_density(state.specific_internal_energy[c]) :
                reference_density;
            // Layered (ALE/Traction-free closure): a traction-free interface
            // cell is a layer of material beside a layer of void. Along the
            // interface both stretch alike, and the normal and shear strain
            // rates are the void's. So the material takes the rate of
            // deformation its exerted stress s + w (P s P - s)
            // (interface_stress) works on, D + w (P D P - D), since
            // s : (P D P) = (P s P) : D: its volume change, deviator,
            // energy predictor and q take that rate, and what it stores and
            // dissipates is the work its corner forces do; void first takes
            // the rest of the cell's volume change. (Under void first for
            // the whole change, the pressure worked on a spreading along the
            // interface that the material did not take, to e < 0; with the
            // full D, the closing void's normal and shear rates drove a
            // deviator that exerts nothing, and the plate flowed
            // plastically at no cost: doc/ale.md.)
            double V_start = state.volume[c], Vm_start = phi * state.volume[c];
            if (!empty && phi < 1. && c < interface_gradient.size() && layered_interface)
              if (const double norm = interface_gradient[c].norm(); norm > 0.)
                {
                  SymmetricTensor<2, 3> &D     = kinematics.rate_of_deformation[c];
                  const double           share =
                    traction_free_share(phi, traction_free_gap / characteristic_length[c]);
                  D += share * (traction_free_stress<dim>(D, interface_gradient[c] / norm) - D);
                  stretch_layers(V_start,
                                 Vm_start,
                                 1. + dt * trace(D),
                                 state.mass[c],
                                 relaxed_density,
                                 has_failed(failed));
                }
            const double material_volume =
              material_volume_after_step(V_start,
                                         g.volume,
                                         Vm_start,
                                         state.mass[c],
                                         relaxed_density,
                                         has_failed(failed),
                                         mixed_cell_closure,
                                         trace(state.stress[c]) > 0.);
            phi                  = material_volume / g.volume;
            // slivers below the minimum fraction carry no stress
            kinematics.empty[c] = !carries_stress(c);
            state.volume[c]      = g.volume;
            state.density[c]     = material_volume > 0. ? state.mass[c] / material_volume :
                                                          reference_density;
          }
        else
          {
            state.volume[c]  = g.volume;
            state.density[c] = state.mass[c] / g.volume;
          }
        if (empty)
          continue;
        characteristic_length[c] = g.characteristic_length();
        // the material's share of the cell (its work per mass in the
        // material's energy predictor is that of the mixture's stress)
        kinematics.midpoint_volume[c] =
          has_void ? state.volume_fraction[c] * gm.volume : gm.volume;
      }
  }

  template <int dim>
  void
  LagrangianBody<dim>::update_artificial_viscosity(const double dt)
  {
    for (unsigned int c = 0; c < state.size(); ++c)
      {
        // void carries no q (its cell may have collapsed: no rate to take)
        if (!(state.mass[c] > 0.))
          {
            state.artificial_viscosity[c] = 0.;
            continue;
          }
        const double div = trace(kinematics.rate_of_deformation[c]);
        const double L   = characteristic_length[c];
        double       q   = 0.;
        if (div < 0.)
          q = state.density[c] * L *
              (quadratic_viscosity * L * div * div -
               linear_viscosity * state.wave_speed[c] * div);
        state.artificial_viscosity[c] = q;
        viscous_work -= q * div * kinematics.midpoint_volume[c] * dt;
        // (a mixed cell's q acts on its material's share of the volume:
        // midpoint_volume is that share)
      }
  }

  template <int dim>
  template <bool axisymmetric>
  void
  LagrangianBody<dim>::compute_forces(const double t, const bool at_kinematics_positions)
  {
    using Modes = HourglassModes<dim>;
    static const Modes modes;
    const unsigned int n_cells = state.size();
    // (empty before the first remap: every mixed cell exerts its mixture
    // stress)
    const std::vector<Tensor<1, dim>> &interface_gradient = interface_normals();
    force                      = 0.;
    double *     f             = force.begin();
    double       dt_min        = 1e300;
    for (unsigned int c = 0; c < n_cells; ++c)
      {
        if (kinematics.is_empty(c))
          {
            // void (or a sliver without stress): no corner forces, no time
            // step; its values are moot
            std::fill_n(&corner_force[c * n_vertices * dim], n_vertices * dim, 0.);
            if (hourglass_control())
              std::fill_n(&hourglass_corner_force[c * n_vertices * dim], n_vertices * dim, 0.);
            continue;
          }
        double x[n_vertices][dim], v[n_vertices][dim];
        gather(c, position, x);
        gather(c, velocity, v);
        CellGeometry<dim> &g = end_geometry[c];
        if (!at_kinematics_positions)
          {
            // on the remapped mesh: the cell's length is that of its new
            // shape (the traction-free gap's share, below)
            compute_geometry<axisymmetric>(x, g);
            characteristic_length[c] = g.characteristic_length();
          }

        SymmetricTensor<2, 3> s = state.stress[c];
        const double          q = state.artificial_viscosity[c];
        for (unsigned int d = 0; d < 3; ++d)
          s[d][d] -= q;
        // a mixed cell's stress is its material's times the volume fraction
        // (void carries none); the hourglass resistance scales alike
        const double phi = has_void ? state.volume_fraction[c] : 1.;
        if (has_void)
          s *= phi;
        // ... and its material exerts none across its interface with the
        // void (ALE/Mixed-cell stress = traction-free interface)
        if (traction_free_interface && phi < 1. && c < interface_gradient.size())
          if (const double norm = interface_gradient[c].norm(); norm > 0.)
            s = interface_stress<dim>(
              s, interface_gradient[c] / norm, phi, traction_free_gap / characteristic_length[c]);

        double fc[n_vertices][dim];
        double sum_sq = 0.;
        for (unsigned int k = 0; k < n_vertices; ++k)
          {
            for (unsigned int i = 0; i < dim; ++i)
              {
                double fi = 0.;
                for (unsigned int j = 0; j < dim; ++j)
                  fi += s[i][j] * g.grad[k][j];
                fc[k][i] = -g.volume * fi;
                sum_sq += g.grad[k][i] * g.grad[k][i];
              }
            if constexpr (axisymmetric)
              {
                fc[k][0] -= g.volume * g.hoop[k] * s[2][2];
                sum_sq += g.hoop[k] * g.hoop[k];
              }
          }

        // the stress (and q) corner forces, for the compatible energy update
        double *corner = &corner_force[c * n_vertices * dim];
        for (unsigned int k = 0; k < n_vertices; ++k)
          for (unsigned int i = 0; i < dim; ++i)
            corner[k * dim + i] = fc[k][i];

        const double rho = state.density[c];
        const double cs  = state.wave_speed[c];
        // Flanagan-Belytschko hourglass control (Int. J. Numer. Meth. Eng.
        // 17, 1981): gamma = h - (h . x_i) b_i is orthogonal to every linear
        // field, so it resists only the modes the one point cannot see
        if (hourglass_control())
          for (unsigned int a = 0; a < Modes::n_modes; ++a)
            {
              double hx[dim] = {};
              for (unsigned int k = 0; k < n_vertices; ++k)
                for (unsigned int i = 0; i < dim; ++i)
                  hx[i] += modes.h[a][k] * x[k][i];
              double gamma[n_vertices], gamma_sq = 0.;
              for (unsigned int k = 0; k < n_vertices; ++k)
                {
                  gamma[k] = modes.h[a][k];
                  for (unsigned int i = 0; i < dim; ++i)
                    gamma[k] -= hx[i] * g.grad[k][i];
                  gamma_sq += gamma[k] * gamma[k];
                }
              const double C = hourglass_coefficient * phi * rho * cs * g.volume *
                               std::sqrt(sum_sq) / gamma_sq;
              // the stiffness form integrates the same rate into a
              // generalized hourglass stress (Flanagan & Belytschko 1981)
              // with the modulus epsilon rho c^2; the stress is kept in the
              // global axes (not rotated with the cell)
              const double K =
                hourglass_stiffness * phi * rho * cs * cs * g.volume * sum_sq / gamma_sq;
              for (unsigned int i = 0; i < dim; ++i)
                {
                  double rate = 0.;
                  for (unsigned int k = 0; k < n_vertices; ++k)
                    rate += gamma[k] * v[k][i];
                  double stress = 0.;
                  if (hourglass_stiffness > 0.)
                    {
                      double &integrated = hourglass_stress[(c * Modes::n_modes + a) * dim + i];
                      integrated += K * 2. * half_step * rate;
                      stress = integrated;
                    }
                  for (unsigned int k = 0; k < n_vertices; ++k)
                    fc[k][i] -= C * gamma[k] * rate + stress * gamma[k];
                }
            }
        if (hourglass_control())
          {
            double *hg = &hourglass_corner_force[c * n_vertices * dim];
            for (unsigned int k = 0; k < n_vertices; ++k)
              for (unsigned int i = 0; i < dim; ++i)
                hg[k * dim + i] = fc[k][i] - corner[k * dim + i];
          }

        const unsigned int *dofs = &cell_dofs[c * n_vertices * dim];
        for (unsigned int k = 0; k < n_vertices; ++k)
          for (unsigned int i = 0; i < dim; ++i)
            f[dofs[k * dim + i]] += fc[k][i];

        // time step (Flanagan & Belytschko: L = sqrt(2 / (b . b))), the
        // sound speed raised by the viscosity's Q. The linear term counts
        // whether or not the cell compresses now: it acts as soon as the
        // cell does. (Switched on the sign of div, as in Flanagan and
        // Belytschko's Q, the step depended on the round-off of a uniform
        // motion: a rod in free flight has div = +-1e-11 1/s, and the step
        // changed by 6 % between the forward and the reverse-ballistic
        // frame; doc/shism.md.) The quadratic term vanishes at div = 0.
        const double L   = std::sqrt(2. / sum_sq);
        const double div = trace(kinematics.rate_of_deformation[c]);
        const double Q =
          linear_viscosity * cs + (div < 0. ? -quadratic_viscosity * L * div : 0.);
        dt_min = std::min(dt_min, L / (Q + std::sqrt(Q * Q + cs * cs)));
        // and no corner may collapse within the step (the CFL number takes
        // its share of this time too): at 4000 m/s the remap left a cell of
        // 0.7 % material at the rod's eroded tip with a corner near 180
        // degrees, which the one-point step does not see (doc/ale.md)
        dt_min = std::min(dt_min, q1::corner_collapse_time(x, v));
      }
    local_time_step = dt_min;
    condense_and_compress(force);
    if (!boundary_conditions.pressure.empty()) // collective: on every rank
      {
        apply_pressure(t);
        double *      fo = force.begin();
        const double *p  = external_force.begin();
        for (unsigned int i = 0; i < inverse_mass.size(); ++i)
          fo[i] += p[i];
      }
  }

  template <int dim>
  void
  LagrangianBody<dim>::apply_pressure(const double t)
  {
    external_force = 0.;
    double *fe_ext = external_force.begin();
    auto &  p_fun  = *boundary_conditions.pressure_function;
    p_fun.set_time(t);
    const bool axisymmetric = geometry == Geometry::axisymmetric;
    for (const auto &pf : pressure_faces)
      {
        double x[n_vertices][dim];
        gather(pf.cell, position, x);
        double centre[dim] = {};
        for (unsigned int k = 0; k < n_vertices; ++k)
          for (unsigned int d = 0; d < dim; ++d)
            centre[d] += x[k][d] / n_vertices;
        const double p = p_fun.value(pf.reference_centre);
        double       nodal[n_vertices / 2][dim];
        if constexpr (dim == 2)
          {
            const double *a = x[pf.vertices[0]], *b = x[pf.vertices[1]];
            double        n[2] = {b[1] - a[1], a[0] - b[0]}; // |n| = length
            if (n[0] * (0.5 * (a[0] + b[0]) - centre[0]) +
                  n[1] * (0.5 * (a[1] + b[1]) - centre[1]) <
                0.)
              n[0] = -n[0], n[1] = -n[1];
            // int N_k p n dA with dA = 2 pi r ds in axisymmetry (exact for
            // linear N and r)
            const double wa =
              axisymmetric ? 2. * M_PI * (2. * a[0] + b[0]) / 6. : 0.5;
            const double wb =
              axisymmetric ? 2. * M_PI * (a[0] + 2. * b[0]) / 6. : 0.5;
            for (unsigned int d = 0; d < 2; ++d)
              {
                nodal[0][d] = -p * n[d] * wa;
                nodal[1][d] = -p * n[d] * wb;
              }
          }
        else
          {
            // face vertices in lexicographic order: diagonals 0-3 and 1-2
            const double *p0 = x[pf.vertices[0]], *p1 = x[pf.vertices[1]],
                         *p2 = x[pf.vertices[2]], *p3 = x[pf.vertices[3]];
            double d1[3], d2[3], n[3], mid[3];
            for (unsigned int d = 0; d < 3; ++d)
              {
                d1[d]  = p3[d] - p0[d];
                d2[d]  = p2[d] - p1[d];
                mid[d] = 0.25 * (p0[d] + p1[d] + p2[d] + p3[d]);
              }
            n[0] = 0.5 * (d1[1] * d2[2] - d1[2] * d2[1]);
            n[1] = 0.5 * (d1[2] * d2[0] - d1[0] * d2[2]);
            n[2] = 0.5 * (d1[0] * d2[1] - d1[1] * d2[0]);
            double s = 0.;
            for (unsigned int d = 0; d < 3; ++d)
              s += n[d] * (mid[d] - centre[d]);
            const double sign = s < 0. ? -1. : 1.;
            for (unsigned int k = 0; k < 4; ++k)
              for (unsigned int d = 0; d < 3; ++d)
                nodal[k][d] = -0.25 * p * sign * n[d];
          }
        const unsigned int *dofs = &cell_dofs[pf.cell * n_vertices * dim];
        for (unsigned int k = 0; k < n_vertices / 2; ++k)
          for (unsigned int d = 0; d < dim; ++d)
            fe_ext[dofs[pf.vertices[k] * dim + d]] += nodal[k][d];
      }
    condense_and_compress(external_force);
  }

  template <int dim>
  void
  LagrangianBody<dim>::save_state()
  {
    saved_position = position;
    saved_velocity = velocity;
    saved_force    = force;
    saved_state    = state;
    saved_hourglass_stress = hourglass_stress;
  }

  template <int dim>
  void
  LagrangianBody<dim>::restore_state()
  {
    position = saved_position;
    velocity = saved_velocity;
    force    = saved_force;
    state    = saved_state;
    hourglass_stress = saved_hourglass_stress;
  }

  template <int dim>
  void
  LagrangianBody<dim>::fail(const std::string & quantity,
                            const Point<dim> &  where,
                            const std::string & detail) const
  {
    std::ostringstream msg;
    msg << "body '" << body_name << "': " << quantity << " at x = (" << where
        << ")";
    if (!detail.empty())
      msg << ", " << detail;
    throw SimulationFailure(msg.str());
  }

  template <int dim>
  void
  LagrangianBody<dim>::begin_step(const double t,
                                  const double dt,
                                  TimerOutput &timer)
  {
    {
      TimerOutput::Scope scope(timer, "step - save last good state");
      save_state();
    }
    TimerOutput::Scope scope(timer, "step - kick, drift, BCs");
    half_step      = 0.5 * dt;
    contact_active = false;
    kick(0.5 * dt, t + 0.5 * dt);
  }

  template <int dim>
  void
  LagrangianBody<dim>::restore_last_good()
  {
    restore_state();
  }

  template <int dim>
  void
  LagrangianBody<dim>::end_step(const double t, const double dt, TimerOutput &timer)
  {
    const bool axisymmetric = geometry == Geometry::axisymmetric;
    std::string local_failure;
    try
      {
        {
          TimerOutput::Scope scope(timer, "step - kick, drift, BCs");
          if (contact_active)
            book_contact_velocity_change();
          drift_velocity = velocity;
          drift(dt);
        }
        TimerOutput::Scope scope(timer, "step - kinematics");
        if (axisymmetric)
          compute_kinematics<true>(dt);
        else
          compute_kinematics<false>(dt);
      }
    catch (const SimulationFailure &e)
      {
        local_failure = e.what();
      }
    const bool failed_here = !local_failure.empty();
    if (Utilities::MPI::logical_or(failed_here, communicator))
      throw SimulationFailure(failed_here ? local_failure :
                                            "(found on another rank)");

    {
      // q^{n+1} first: the energy equation of the material includes its work
      TimerOutput::Scope scope(timer, "step - stress update");
      update_artificial_viscosity(dt);
      kinematics.time = t + dt;
      material->update(kinematics, state);
    }
    {
      TimerOutput::Scope scope(timer, "step - forces");
      if (axisymmetric)
        compute_forces<true>(t + dt, true);
      else
        compute_forces<false>(t + dt, true);
    }
    {
      TimerOutput::Scope scope(timer, "step - kick, drift, BCs");
      kick(0.5 * dt, t + dt);
    }

    // finite everywhere?
    bool         finite = std::isfinite(local_time_step);
    unsigned int bad    = 0;
    for (unsigned int i = 0; i < inverse_mass.size() && finite; ++i)
      if (!std::isfinite(velocity.local_element(i)))
        {
          finite = false;
          bad    = i;
        }
    if (Utilities::MPI::logical_or(!finite, communicator))
      {
        std::string detail = "(found on another rank)";
        if (!finite)
          {
            Point<dim> where;
            for (unsigned int d = 0; d < dim; ++d)
              where[d] = position.local_element(bad - bad % dim + d);
            detail = "body '" + body_name +
                     "': velocity is not finite at x = (" +
                     Utilities::to_string(where[0]) + ", " +
                     Utilities::to_string(where[1]) + ")";
          }
        throw SimulationFailure(detail);
      }
    erode();
  }

  template <int dim>
  void
  LagrangianBody<dim>::remap(const double t, TimerOutput &timer)
  {
    if (eulerian && ++steps_since_remap == remap_interval)
      {
        TimerOutput::Scope scope(timer, "step - remap");
        remap_to_reference(t);
        steps_since_remap = 0;
      }
  }

  template <int dim>
  std::set<types::boundary_id>
  LagrangianBody<dim>::boundary_ids() const
  {
    const auto ids = Utilities::MPI::compute_set_union(
      triangulation.get_boundary_ids(), communicator);
    return std::set<types::boundary_id>(ids.begin(), ids.end());
  }

  template <int dim>
  SurfaceExtract<dim>
  LagrangianBody<dim>::extract_surface(
    const std::set<types::boundary_id> &ids) const
  {
    using Extract              = SurfaceExtract<dim>;
    const auto &       part    = *velocity.get_partitioner();
    const unsigned int n_owned = inverse_mass.size();
    Extract            out;
    std::set<types::global_dof_index> nodes_done, points_done;
    std::vector<types::global_dof_index> dof_indices(fe.n_dofs_per_cell());

    // the nodes a vertex's x dof stands for: itself or its hanging-node masters
    auto combination = [&](const types::global_dof_index x_dof) {
      typename Extract::Combination c;
      if (const auto *entries =
            hanging_node_constraints.get_constraint_entries(x_dof))
        for (const auto &[master, weight] : *entries)
          c.emplace_back(master, weight);
      else
        c.emplace_back(x_dof, 1.);
      return c;
    };
    // an owned node: every component's dof and inverse mass (0 where a
    // boundary condition sets the velocity)
    auto add_node = [&](const types::global_dof_index x_dof,
                        const types::global_dof_index (&dofs)[dim],
                        const Point<dim> &              reference) {
      const unsigned int local = part.global_to_local(x_dof);
      if (local >= n_owned || !nodes_done.insert(x_dof).second)
        return;
      typename Extract::Node node;
      node.id        = x_dof;
      node.reference = reference;
      for (unsigned int d = 0; d < dim; ++d)
        {
          const unsigned int l = part.global_to_local(dofs[d]);
          node.local_dofs[d]   = l;
          node.inverse_mass[d] = velocity_is_set[l] ? 0. : inverse_mass[l];
        }
      out.nodes.push_back(node);
    };

    // erosion: eroded cells are not part of the body, and the faces they
    // expose join the surface
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned() && !cell->is_ghost())
          continue;
        if (is_eroded(cell))
          continue;
        cell->get_dof_indices(dof_indices);
        for (const unsigned int f : cell->face_indices())
          {
            const bool on_surface = cell->face(f)->at_boundary() ?
                                      ids.count(cell->face(f)->boundary_id()) > 0 :
                                      exposed_by_erosion(cell, f);
            if (!on_surface)
              continue;
            typename Extract::Face face;
            for (unsigned int k = 0; k < Extract::n_face_vertices; ++k)
              {
                const unsigned int v =
                  GeometryInfo<dim>::face_to_cell_vertices(f, k);
                types::global_dof_index dofs[dim];
                for (unsigned int d = 0; d < dim; ++d)
                  dofs[d] = dof_indices[fe.component_to_system_index(d, v)];
                face.vertices[k]   = combination(dofs[0]);
                face.vertex_ids[k] = dofs[0];
                if (face.vertices[k].size() == 1)
                  add_node(dofs[0], dofs, cell->vertex(v));
                if (part.in_local_range(dofs[0]) &&
                    points_done.insert(dofs[0]).second)
                  out.points.push_back(
                    {dofs[0], face.vertices[k], cell->vertex(v)});
              }
            if (!cell->is_locally_owned())
              continue;
            // orient the face outward in the reference configuration
            if (face_points_inward(cell, f))
              {
                std::swap(face.vertices[1], face.vertices[face_swap_vertex<dim>]);
                std::swap(face.vertex_ids[1], face.vertex_ids[face_swap_vertex<dim>]);
              }
            face.reference_centre = cell->face(f)->center();
            out.faces.push_back(std::move(face));
          }
      }
    return out;
  }

  template <int dim>
  void
  LagrangianBody<dim>::apply_contact_velocity_change(
    const std::vector<unsigned int> &local_dofs,
    const std::vector<double> &      dv)
  {
    if (!contact_active)
      contact_velocity_change = 0.;
    contact_active  = true;
    double *      v = velocity.begin();
    double *      w = contact_velocity_change.begin();
    const double *m = mass.begin();
    const double *f = force.begin();
    for (unsigned int k = 0; k < local_dofs.size(); ++k)
      {
        const unsigned int i = local_dofs[k];
        // the kinetic-energy change m dv (v + dv / 2), less the extra work
        // of f^n booked in book_contact_velocity_change()
        contact_work +=
          m[i] * dv[k] * (v[i] + 0.5 * dv[k]) - half_step * f[i] * dv[k];
        v[i] += dv[k];
        w[i] += dv[k];
      }
    velocity.update_ghost_values();
    distribute_constraints(velocity);
  }

  template <int dim>
  void
  LagrangianBody<dim>::book_contact_velocity_change()
  {
    // the first kick booked f^n with the velocity before contact; the step
    // moves the nodes with the corrected one: book f^n . dv h as well
    contact_velocity_change.update_ghost_values();
    distribute_constraints(contact_velocity_change);
    book_corner_work(half_step, contact_velocity_change, contact_velocity_change);
    if (!boundary_conditions.pressure.empty())
      {
        const double *fe_ext = external_force.begin();
        const double *dv     = contact_velocity_change.begin();
        for (unsigned int i = 0; i < inverse_mass.size(); ++i)
          external_work += half_step * fe_ext[i] * dv[i];
      }
  }

  template <int dim>
  double
  LagrangianBody<dim>::stable_time_step() const
  {
    return Utilities::MPI::min(local_time_step, communicator);
  }

  template <int dim>
  std::string
  LagrangianBody<dim>::non_finite_report() const
  {
    const std::pair<const char *, double> totals[] = {{"hourglass work", hourglass_work},
                                                      {"viscous work", viscous_work},
                                                      {"damping work", damping_work},
                                                      {"external work", external_work},
                                                      {"contact work", contact_work},
                                                      {"remap dissipation", remap_dissipation},
                                                      {"outflow energy", outflow_energy}};
    std::string where;
    for (const auto &[name, value] : totals)
      if (!std::isfinite(value))
        where += std::string(where.empty() ? "" : ", ") + name + " = " +
                 Utilities::to_string(value);
    for (unsigned int c = 0; c < state.size(); ++c)
      {
        double trace_of_stress = 0.;
        for (unsigned int d = 0; d < 3; ++d)
          trace_of_stress += state.stress[c][d][d];
        const std::pair<const char *, double> values[] = {
          {"mass", state.mass[c]},
          {"specific internal energy", state.specific_internal_energy[c]},
          {"density", state.density[c]},
          {"stress (trace)", trace_of_stress}};
        for (const auto &[name, value] : values)
          if (!std::isfinite(value))
            {
              std::ostringstream s;
              s << (where.empty() ? "" : "; ") << name << " = " << value
                << " in the cell at x = (" << cell_centre(c) << "), reference centre "
                << cell_reference_centre[c][0] << ", " << cell_reference_centre[c][1];
              return "body '" + body_name + "': " + where + s.str();
            }
      }
    for (unsigned int i = 0; i < inverse_mass.size(); ++i)
      if (!std::isfinite(velocity.local_element(i)))
        {
          Point<dim> node;
          for (unsigned int d = 0; d < dim; ++d)
            node[d] = position.local_element(i - i % dim + d);
          std::ostringstream s;
          s << (where.empty() ? "" : "; ") << "velocity = " << velocity.local_element(i)
            << " at the node x = (" << node << ")";
          return "body '" + body_name + "': " + where + s.str();
        }
    return where.empty() ? "" : "body '" + body_name + "': " + where;
  }

  template <int dim>
  EnergyLedger
  LagrangianBody<dim>::ledger() const
  {
    EnergyLedger       l;
    const unsigned int n_owned = inverse_mass.size();
    for (unsigned int i = 0; i < n_owned; ++i)
      {
        const double m = mass.local_element(i), v = velocity.local_element(i);
        l.kinetic += 0.5 * m * v * v;
        l.momentum[dof_component[i]] += m * v;
      }
    double quality = 1.;
    for (unsigned int c = 0; c < state.size(); ++c)
      {
        l.internal += state.mass[c] * state.specific_internal_energy[c];
        l.mass += state.mass[c];
        if (!(state.mass[c] > 0.))
          continue; // the quality of the cells with material
        quality = std::min(quality, scaled_jacobian(c, position));
      }
    l.hourglass     = hourglass_work;
    l.viscous       = viscous_work;
    l.damping       = damping_work;
    l.external_work = external_work;
    l.contact_work  = contact_work;
    double values[19] = {l.contact_work,
                        remap_dissipation,
                        outflow_energy,
                        outflow_mass,
                        l.kinetic,
                        l.internal,
                        l.hourglass,
                        l.viscous,
                        l.damping,
                        l.external_work,
                        l.momentum[0],
                        l.momentum[1],
                        l.momentum[2],
                        outflow_momentum[0],
                        outflow_momentum[1],
                        outflow_momentum[2],
                        support_impulse[0],
                        support_impulse[1],
                        support_impulse[2]};
    double mass_sum  = Utilities::MPI::sum(l.mass, communicator);
    double sums[19];
    Utilities::MPI::sum(ArrayView<const double>(values, 19),
                        communicator,
                        ArrayView<double>(sums, 19));
    EnergyLedger g;
    g.contact_work      = sums[0];
    g.remap_dissipation = sums[1];
    g.outflow_energy    = sums[2];
    g.outflow_mass      = sums[3];
    std::copy(sums + 4, sums + 13, values);
    g.kinetic       = values[0];
    g.internal      = values[1];
    g.hourglass     = values[2];
    g.viscous       = values[3];
    g.damping       = values[4];
    g.external_work = values[5];
    g.momentum      = {{values[6], values[7], values[8]}};
    g.outflow_momentum = {{sums[13], sums[14], sums[15]}};
    g.support_impulse  = {{sums[16], sums[17], sums[18]}};
    g.mass          = mass_sum;
    g.min_scaled_jacobian = Utilities::MPI::min(quality, communicator);
    return g;
  }

  template class LagrangianBody<2>;
  template class LagrangianBody<3>;
} // namespace shism
