#include <cctype>
#include <fstream>
#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <regex>
#include <sstream>

namespace meshfrac
{
  std::string
  collapse_whitespace(const std::string &text)
  {
    std::string result;
    bool        pending_blank = false;
    for (const char c : text)
      {
        if (std::isspace(static_cast<unsigned char>(c)))
          pending_blank = !result.empty();
        else
          {
            if (pending_blank)
              result += ' ';
            pending_blank = false;
            result += c;
          }
      }
    return result;
  }



  std::string
  format_number(const double value)
  {
    std::ostringstream out;
    out << value;
    return out.str();
  }



  std::string
  describe_entry(const std::string &path, const double value)
  {
    return path + " = " + format_number(value);
  }



  void
  parse_parameter_file(dealii::ParameterHandler &prm,
                       const std::string        &filename)
  {
    {
      std::ifstream probe(filename);
      if (!probe)
        throw InputError("cannot open parameter file '" + filename + "'");
    }
    try
      {
        prm.parse_input(filename,
                        "",
                        /*skip_undefined=*/false,
                        /*assert_mandatory_entries_are_found=*/true);
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::ostringstream info;
        e.print_info(info);
        // deal.II writes "Line <N> of file <NAME>: ..." (sometimes without the
        // closing '>'); say "NAME:N: ..." as compilers do.
        static const std::regex location(
          R"(^Line <([0-9]+)> of file <([^>:]*)>?: *)");
        throw InputError(std::regex_replace(collapse_whitespace(info.str()),
                                            location,
                                            "$2:$1: "));
      }
  }
} // namespace meshfrac
