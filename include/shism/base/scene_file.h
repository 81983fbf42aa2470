#pragma once

#include <deal.II/base/parameter_handler.h>

#include <shism/base/geometry.h>

#include <string>
#include <vector>

namespace shism
{
  /**
   * A scene file: the ParameterHandler with every section a scene can have,
   * parsed in two passes (the first reads Geometry, the body names and the
   * contact pair names, which
   * decide what the second declares). Every error becomes an InputError
   * naming the file, the line, the entry and what is accepted.
   *
   * `settings` ("Section/Subsection/Entry=value", from the command line's
   * --set) are applied after the file, so that a study driver can vary one
   * entry of a scene without copying it.
   */
  class SceneFile
  {
  public:
    /// Parse `file`; `file` empty: declare with one body "body" and one
    /// contact pair "pair" (for --print-parameters).
    explicit SceneFile(const std::string &             file,
                       const std::vector<std::string> &settings = {});

    dealii::ParameterHandler prm;
    std::string              file;
    Geometry                 geometry;
    std::vector<std::string> body_names;
    std::vector<std::string> contact_names;

    static std::string
    body_section(const std::string &name)
    {
      return "Body " + name;
    }

    static std::string
    contact_section(const std::string &name)
    {
      return "Contact " + name;
    }

  private:
    void
    declare_all();
    void
    parse_with_clear_errors();
    void
    apply_setting(const std::string &setting);
  };
} // namespace shism
