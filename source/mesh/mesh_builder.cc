#include <deal.II/base/function_parser.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>

#include <shism/base/input_error.h>
#include <shism/mesh/mesh_builder.h>

#include <fstream>
#include <sstream>

namespace shism
{
  namespace
  {
    const char *generator_names =
      "hyper_rectangle|subdivided_hyper_rectangle|hyper_cube|"
      "subdivided_hyper_cube|hyper_shell|cylinder|subdivided_cylinder|"
      "cylinder_shell|hyper_ball|quarter_hyper_ball|half_hyper_ball|gmsh file|"
      "shism penetrator|shism target";
  }

  void
  MeshBuilder::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Generator",
                      "subdivided_hyper_rectangle",
                      dealii::Patterns::Selection(generator_names),
                      "A deal.II GridGenerator function by name, 'gmsh file' "
                      "to read 'Mesh file', or the penetrator's or the target's "
                      "mesh of the scene's SHISM/Geometry (the body must then be "
                      "the SHISM section's Penetrator or Target). Lengths in m.");
    prm.declare_entry(
      "Arguments",
      "1,1 : 0,0 : 1,1 : true",
      dealii::Patterns::Anything(),
      "Arguments of the GridGenerator function, separated by ':' (points and "
      "lists by ','), as for GridGenerator::generate_from_name_and_arguments; "
      "e.g. for subdivided_hyper_rectangle 'nx,ny : x0,y0 : x1,y1 : colorize'. "
      "Lengths in m. With colorize = true the faces x = x0, x1, y = y0, y1 "
      "(, z = z0, z1) get boundary ids 0, 1, 2, 3 (, 4, 5).");
    prm.declare_entry("Mesh file",
                      "",
                      dealii::Patterns::Anything(),
                      "Gmsh .msh file for Generator = gmsh file (relative to "
                      "the scene file's folder or absolute); coordinates in m.");
    prm.declare_entry("Global refinement",
                      "0",
                      dealii::Patterns::Integer(0, 20),
                      "Number of global refinements of the coarse mesh.");
    prm.declare_entry(
      "Local refinement",
      "0",
      dealii::Patterns::Anything(),
      "Function of position (x, y[, z], in m) giving the number of extra "
      "refinement levels wanted there (rounded down); cells whose centre "
      "asks for more are refined until they have it. E.g. a band: "
      "'if(x > 0.4 && x < 0.6, 2, 0)'.");
  }

  void
  MeshBuilder::parse_parameters(dealii::ParameterHandler &prm,
                                const ParameterContext &  ctx)
  {
    context           = ctx;
    generator         = prm.get("Generator");
    arguments         = prm.get("Arguments");
    mesh_file         = prm.get("Mesh file");
    global_refinement = prm.get_integer("Global refinement");
    local_refinement  = prm.get("Local refinement");
    if (generator == "gmsh file")
      {
        if (mesh_file.empty())
          throw InputError::for_entry(context.file,
                                      context.section,
                                      "Mesh file",
                                      "Generator = gmsh file needs a file name",
                                      "the path of a Gmsh .msh file");
        if (mesh_file[0] != '/')
          {
            const auto slash = context.file.rfind('/');
            if (slash != std::string::npos)
              mesh_file = context.file.substr(0, slash + 1) + mesh_file;
          }
        if (!std::ifstream(mesh_file))
          throw InputError::for_entry(context.file,
                                      context.section,
                                      "Mesh file",
                                      "cannot read '" + mesh_file + "'",
                                      "a readable Gmsh .msh file");
      }
  }

  template <int dim>
  void
  MeshBuilder::build(dealii::parallel::distributed::Triangulation<dim> &tria,
                     const unsigned int extra_global_refinement,
                     const std::function<void(dealii::Triangulation<dim> &)> &coarse_mesh) const
  {
    const bool from_scene = generator.rfind("shism ", 0) == 0;
    if (from_scene && !coarse_mesh)
      throw InputError::for_entry(context.file,
                                  context.section,
                                  "Generator",
                                  "'" + generator + "' needs a SHISM section that names this body "
                                    "as its " + generator.substr(6),
                                  "a GridGenerator name or gmsh file, or a SHISM scene");
    try
      {
        if (from_scene)
          coarse_mesh(tria);
        else if (generator == "gmsh file")
          {
            dealii::GridIn<dim> grid_in;
            grid_in.attach_triangulation(tria);
            std::ifstream in(mesh_file);
            grid_in.read_msh(in);
          }
        else
          dealii::GridGenerator::generate_from_name_and_arguments(tria,
                                                                  generator,
                                                                  arguments);
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::ostringstream info;
        e.print_info(info);
        throw InputError::for_entry(
          context.file,
          context.section,
          generator == "gmsh file" ? "Mesh file" : "Arguments",
          "cannot build the mesh (" + generator + " in " +
            std::to_string(dim) + "D): " + info.str(),
          generator == "gmsh file" ?
            "a Gmsh file of " + std::to_string(dim) + "D quadrilaterals/hexahedra" :
            "the arguments of GridGenerator::" + generator);
      }
    catch (const std::exception &e)
      {
        throw InputError::for_entry(context.file,
                                    context.section,
                                    "Arguments",
                                    "cannot build the mesh: " +
                                      std::string(e.what()),
                                    "the arguments of GridGenerator::" +
                                      generator);
      }

    tria.refine_global(global_refinement + extra_global_refinement);

    dealii::FunctionParser<dim> levels(1);
    try
      {
        levels.initialize(dim == 2 ? "x,y" : "x,y,z",
                          local_refinement,
                          {{"pi", M_PI}});
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::ostringstream info;
        e.print_info(info);
        throw InputError::for_entry(context.file,
                                    context.section,
                                    "Local refinement",
                                    "cannot parse the function: " + info.str(),
                                    "a function of x, y[, z]");
      }
    const unsigned int base = tria.n_global_levels() - 1;
    for (unsigned int sweep = 0; sweep < 20; ++sweep)
      {
        bool any = false;
        for (const auto &cell : tria.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              const double wanted = levels.value(cell->center());
              if (wanted >= 1. &&
                  cell->level() < static_cast<int>(base + std::floor(wanted)))
                {
                  cell->set_refine_flag();
                  any = true;
                }
            }
        if (dealii::Utilities::MPI::logical_or(any, tria.get_communicator()) ==
            false)
          break;
        tria.execute_coarsening_and_refinement();
      }
  }

  std::string
  MeshBuilder::description() const
  {
    std::ostringstream s;
    s << (generator == "gmsh file" ? "gmsh " + mesh_file :
                                     generator + "(" + arguments + ")")
      << ", " << global_refinement << " global refinements";
    if (local_refinement != "0")
      s << ", local refinement " << local_refinement;
    return s.str();
  }

  template void
  MeshBuilder::build(dealii::parallel::distributed::Triangulation<2> &,
                     unsigned int,
                     const std::function<void(dealii::Triangulation<2> &)> &) const;
  template void
  MeshBuilder::build(dealii::parallel::distributed::Triangulation<3> &,
                     unsigned int,
                     const std::function<void(dealii::Triangulation<3> &)> &) const;
} // namespace shism
