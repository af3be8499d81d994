#ifndef meshfrac_loading_loading_parameters_h
#define meshfrac_loading_loading_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace meshfrac
{
  namespace Loading
  {
    /**
     * Subsection Loading: the pressure on the inner surface of the tube.
     */
    struct LoadingParameters
    {
      /// "constant pressure", "Taylor wave" or "pressure table".
      std::string model     = "Taylor wave";
      double      pressure  = 0;
      double      ramp_time = 0;

      /// Declare subsection Loading in @p prm.
      static void
      declare(dealii::ParameterHandler &prm);

      /// Read the values from @p prm.
      void
      parse(dealii::ParameterHandler &prm);
    };
  } // namespace Loading
} // namespace meshfrac

#endif
