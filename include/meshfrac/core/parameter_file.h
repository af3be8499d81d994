#ifndef meshfrac_core_parameter_file_h
#define meshfrac_core_parameter_file_h

#include <deal.II/base/parameter_handler.h>
#include <string>

namespace meshfrac
{
  /**
   * Read the parameter file @p filename into @p prm (whose entries must have
   * been declared). Every problem - a missing file, an unknown entry or
   * subsection, a value that does not match its pattern - is turned into an
   * InputError with a one-line message that names the file, the line and the
   * entry.
   */
  void
  parse_parameter_file(dealii::ParameterHandler &prm,
                       const std::string        &filename);

  /**
   * Collapse all runs of white space (including new lines) in @p text into
   * single blanks and trim both ends: deal.II's multi-line exception texts
   * become one line.
   */
  std::string
  collapse_whitespace(const std::string &text);

  /**
   * A number as a user would write it in a parameter file (shortest form,
   * e.g. "0.0254", "3e-4"), for messages.
   */
  std::string
  format_number(double value);

  /**
   * "Entry/Path = value" for messages that name a numeric entry.
   */
  std::string
  describe_entry(const std::string &path, double value);
} // namespace meshfrac

#endif
