// Convergence: on the example scene, the error against a render with a 32 times smaller
// step falls as the step is halved, at the rate of the midpoint rule (about 4 per
// halving) without shading, and at least linearly with shading (the gradient of the
// trilinear field, hence the shaded colour, jumps across cell faces, and the midpoint
// rule is first order across a jump); the automatic step is within the accuracy target
// (RMSE <= 1/255).
#include "TerrainScene.h"

using namespace curvilinear_test;

int TestCurvilinearConvergence(int, char*[])
{
  vtkCurvilinearRayCaster::UseThreadedBackend();
  TerrainScene scene;
  vtkNew<vtkCurvilinearRayCaster> caster;
  scene.Configure(caster, 96);
  for (bool shade : { false, true })
  {
    scene.Property->SetShade(shade);
    caster->SetSampleDistance(0.0);
    RenderImage(caster);
    const double automatic = caster->GetEffectiveSampleDistance();
    caster->SetSampleDistance(automatic / 32);
    const std::vector<float> reference = RenderImage(caster);
    std::vector<double> errors;
    for (double factor : { 2.0, 1.0, 0.5, 0.25 })
    {
      caster->SetSampleDistance(automatic * factor);
      double rmse, largest;
      Compare(RenderImage(caster), reference, rmse, largest);
      errors.push_back(rmse);
      std::cout << (shade ? "shaded" : "unshaded") << " step " << automatic * factor
                << ": RMSE " << rmse * 255 << "/255, max " << largest * 255 << "/255\n";
    }
    bool ok = true;
    for (std::size_t n = 1; n < errors.size(); ++n)
    {
      ok &= Expect(errors[n] < errors[n - 1], "error falls when the step is halved");
    }
    const double order = shade ? 1.6 : 2.5;
    ok &= Expect(errors[2] / errors[3] > order, "convergence (error ratio " +
        std::to_string(errors[2] / errors[3]) + " when the step is halved)");
    ok &= Expect(errors[1] <= 1.0 / 255, "automatic step within RMSE 1/255");
    if (!ok)
    {
      return EXIT_FAILURE;
    }
  }
  return EXIT_SUCCESS;
}
