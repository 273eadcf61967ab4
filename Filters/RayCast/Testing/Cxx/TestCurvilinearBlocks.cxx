// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Several grids rendered together. Three boxes in a row along x, given in shuffled order
// and each with its own constant field and colour, seen head-on along +x and along -x:
// every pixel must be the analytic front-to-back composite of the three slabs in depth
// order (red, green, blue one way, the reverse the other way). The same boxes rendered by
// three separate casters as fragments (as three MPI ranks would) and composited must give
// the same image, for composite and maximum intensity. And the example grid cut into
// blocks that share faces renders like the whole grid bit for bit (each block is walked up
// to the shared face, none twice), and like it to rounding when the blocks sit on separate
// casters whose fragments are composited, as on separate ranks.
#include "TerrainScene.h"

#include "vtkCurvilinearSystem.h"
#include "vtkExtractGrid.h"
#include "vtkIdTypeArray.h"
#include "vtkMultiBlockDataSet.h"

using namespace curvilinear_test;

namespace
{
const double Opacity[3] = { 0.5, 0.3, 0.6 };

/// Box x in [x0, x0 + 1], y, z in [0, 1], with field value `value` everywhere.
vtkSmartPointer<vtkStructuredGrid> Slab(double x0, double value)
{
  auto grid = MakeGrid(5, 4, 4,
    [x0](int i, int j, int k)
    {
      // Interior points moved, faces planar: still exactly the box.
      const double bump = (i % 4 && j % 3 && k % 3) ? 0.05 : 0.0;
      return Point{ x0 + i / 4.0 + bump, j / 3.0 - bump, k / 3.0 + bump };
    });
  AddPointField(grid, "value", [value](const Point&) { return value; });
  return grid;
}

/// Values 0, 1, 2: red, green, blue, each with its opacity.
vtkSmartPointer<vtkVolumeProperty> SlabProperty()
{
  auto property = MakeProperty({ { 0.0, 1, 0, 0 }, { 1.0, 0, 1, 0 }, { 2.0, 0, 0, 1 } },
    { { 0.0, Opacity[0] }, { 1.0, Opacity[1] }, { 2.0, Opacity[2] } }, 1.0);
  return property;
}

/// Front-to-back composite of unit-length slabs in the given order.
std::array<double, 4> Expected(const std::vector<int>& order)
{
  std::array<double, 4> result = { 0, 0, 0, 0 };
  for (int slab : order)
  {
    // A slab of length 1 with unit distance 1 has opacity 1 - (1 - a)^1 = a.
    const double a = Opacity[slab];
    result[slab] += (1.0 - result[3]) * a;
    result[3] += (1.0 - result[3]) * a;
  }
  return result;
}

bool CheckOrder(vtkCurvilinearRayCaster* caster, vtkCamera* camera, const std::vector<int>& order,
  const char* name)
{
  caster->SetCamera(camera);
  const std::vector<float> image = RenderImage(caster);
  const std::array<double, 4> expected = Expected(order);
  double worst = 0.0;
  for (std::size_t p = 0; p < image.size() / 4; ++p)
  {
    for (int c = 0; c < 4; ++c)
    {
      worst = std::max(worst, std::fabs(image[4 * p + c] - expected[c]));
    }
  }
  std::cout << name << ": largest difference from the analytic composite " << worst << "\n";
  return Expect(
    !image.empty() && worst < 1e-5, std::string(name) + ": slabs composited in depth order");
}

/**
 * Renders each configured rank caster's fragments and composites them with `joint` (as
 * rank 0 would); returns the composited image, empty when a step failed.
 */
std::vector<float> CompositeRanks(vtkCurvilinearRayCaster* joint,
  const std::vector<vtkSmartPointer<vtkCurvilinearRayCaster>>& ranks)
{
  std::vector<vtkIdTypeArray*> offsets;
  std::vector<vtkDoubleArray*> fragments;
  for (const auto& rank : ranks)
  {
    rank->FragmentOutputOn();
    if (!Expect(rank->Render(), "a rank renders its fragments"))
    {
      return {};
    }
    offsets.push_back(rank->GetFragmentOffsets());
    fragments.push_back(rank->GetFragments());
  }
  if (!Expect(joint->CompositeFragments(offsets, fragments), "the ranks' fragments composite"))
  {
    return {};
  }
  vtkFloatArray* composited = joint->GetImage();
  return std::vector<float>(
    composited->GetPointer(0), composited->GetPointer(0) + composited->GetNumberOfValues());
}
} // namespace

int TestCurvilinearBlocks(int, char*[])
{
  vtkCurvilinearSystem::UseThreadedBackend();
  bool ok = true;
  auto red = Slab(0.0, 0.0), green = Slab(1.0, 1.0), blue = Slab(2.0, 2.0);
  vtkNew<vtkMultiBlockDataSet> slabs;
  slabs->SetBlock(0, blue);
  slabs->SetBlock(1, red);
  slabs->SetBlock(2, green);
  auto property = SlabProperty();
  vtkNew<vtkCurvilinearRayCaster> caster;
  caster->SetInputData(slabs);
  caster->SetVolumeProperty(property);
  caster->SetImageSize(24, 24);
  caster->SetEarlyTerminationThreshold(1.0);
  caster->SetSampleDistance(0.07);
  // Parallel views along the row, all rays inside the slabs' cross-section.
  auto alongX = MakeCamera({ -5.0, 0.5, 0.5 }, { 0.0, 0.5, 0.5 }, { 0, 0, 1 }, 30.0, true, 0.4);
  auto backwards = MakeCamera({ 8.0, 0.5, 0.5 }, { 3.0, 0.5, 0.5 }, { 0, 0, 1 }, 30.0, true, 0.4);
  ok &= CheckOrder(caster, alongX, { 0, 1, 2 }, "looking along +x");
  ok &= CheckOrder(caster, backwards, { 2, 1, 0 }, "looking along -x");
  ok &= Expect(caster->GetStatistics().Blocks == 3, "three blocks rendered");

  // Fragments from three separate casters, composited, equal the joint render.
  caster->SetCamera(alongX);
  const std::vector<float> joint = RenderImage(caster);
  for (int blend :
    { vtkCurvilinearRayCaster::COMPOSITE_BLEND, vtkCurvilinearRayCaster::MAXIMUM_INTENSITY_BLEND })
  {
    caster->SetBlendMode(blend);
    const std::vector<float> together = RenderImage(caster);
    std::vector<vtkSmartPointer<vtkCurvilinearRayCaster>> ranks;
    for (vtkStructuredGrid* slab : { green.Get(), blue.Get(), red.Get() })
    {
      auto rank = vtkSmartPointer<vtkCurvilinearRayCaster>::New();
      rank->SetInputData(slab);
      rank->SetVolumeProperty(property);
      rank->SetCamera(alongX);
      rank->SetImageSize(24, 24);
      rank->SetEarlyTerminationThreshold(1.0);
      rank->SetSampleDistance(0.07);
      rank->SetBlendMode(blend);
      ranks.push_back(rank);
    }
    const std::vector<float> fromFragments = CompositeRanks(caster, ranks);
    double rmse, largest;
    Compare(fromFragments, together, rmse, largest);
    std::cout << (blend ? "maximum" : "composite") << ": fragments of three casters against one "
              << "caster with three blocks, largest difference " << largest << "\n";
    ok &=
      Expect(!fromFragments.empty() && largest < 1e-6, "fragments composite to the joint image");
  }
  caster->SetBlendMode(vtkCurvilinearRayCaster::COMPOSITE_BLEND);
  double rmse, largest;
  Compare(joint, RenderImage(caster), rmse, largest);
  ok &= Expect(largest == 0.0, "composite again after maximum intensity");

  // The example grid cut in three blocks along i and two along k (shared faces).
  TerrainScene scene;
  vtkNew<vtkCurvilinearRayCaster> whole;
  scene.Configure(whole, 96);
  whole->SetSampleDistance(4.0);
  const std::vector<float> wholeImage = RenderImage(whole);
  vtkNew<vtkMultiBlockDataSet> pieces;
  const int cuts[4] = { 0, 20, 45, 66 };
  for (int piece = 0; piece < 6; ++piece)
  {
    vtkNew<vtkExtractGrid> extract;
    extract->SetInputData(scene.Grid);
    const int i = piece % 3, k = piece / 3;
    extract->SetVOI(cuts[i], cuts[i + 1], 0, 46, k ? 18 : 0, k ? 36 : 18);
    extract->Update();
    vtkNew<vtkStructuredGrid> block;
    block->ShallowCopy(extract->GetOutput());
    pieces->SetBlock(piece, block);
  }
  vtkNew<vtkCurvilinearRayCaster> cut;
  scene.Configure(cut, 96);
  cut->SetInputData(pieces);
  cut->SetSampleDistance(4.0);
  Compare(RenderImage(cut), wholeImage, rmse, largest);
  std::cout << "example grid in 6 blocks against the whole grid: RMSE " << rmse * 255
            << "/255, largest " << largest * 255 << "/255\n";
  // Each block's cell pieces are the whole grid's cell pieces (the walk cuts rays at cell
  // faces, so a shared face is a cut either way), composited in the same order.
  ok &= Expect(largest == 0.0, "blocks sharing faces render like the whole grid, bit for bit");

  // The same blocks on six "ranks", each a caster of its own keeping fragments.
  std::vector<vtkSmartPointer<vtkCurvilinearRayCaster>> ranks;
  for (unsigned int piece = 0; piece < pieces->GetNumberOfBlocks(); ++piece)
  {
    auto rank = vtkSmartPointer<vtkCurvilinearRayCaster>::New();
    scene.Configure(rank, 96);
    rank->SetInputData(pieces->GetBlock(piece));
    rank->SetSampleDistance(4.0);
    ranks.push_back(rank);
  }
  const std::vector<float> fromRanks = CompositeRanks(whole, ranks);
  Compare(fromRanks, wholeImage, rmse, largest);
  std::cout << "example grid on 6 ranks against the whole grid: RMSE " << rmse * 255
            << "/255, largest " << largest * 255 << "/255\n";
  // Compositing fragments regroups the same products in another order: rounding only.
  ok &= Expect(
    !fromRanks.empty() && largest < 1e-6, "ranks' fragments composite to the whole grid's image");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
