#include <deal.II/base/exceptions.h>
#include <meshfrac/material/hypoelastic_model.h>
#include <meshfrac/material/material_model.h>
#include <meshfrac/material/power_law_flow.h>
#include <meshfrac/material/rate_independent_flow.h>

namespace meshfrac
{
  namespace Material
  {
    std::unique_ptr<MaterialModel>
    create_material_model(const MaterialParameters &parameters)
    {
      if (parameters.model == "elastic")
        return std::make_unique<HypoelasticModel<NoPlasticFlow>>(parameters);
      if (parameters.model == "rate-independent J2")
        return std::make_unique<HypoelasticModel<RateIndependentFlow>>(
          parameters);
      AssertThrow(parameters.model == "Zhou viscoplastic",
                  dealii::ExcMessage("Unknown material model '" +
                                     parameters.model + "'."));
      return std::make_unique<HypoelasticModel<PowerLawFlow>>(parameters);
    }
  } // namespace Material
} // namespace meshfrac
