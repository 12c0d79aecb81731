// The pictures a reader sees: the colour map's lightness, colour bars whose
// labels fit and say when the scale clips, the shared scale of a sheet.
#include "report/heatmap.hpp"
#include "report/images.hpp"
#include "report/pictures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace clusterlab;

namespace {

bool anyLabelContains(const Image& image, const std::string& text)
{
  for(const TextBox& b : image.labels)
    if(b.text.find(text) != std::string::npos)
      return true;
  return false;
}

void expectLabelsInside(const Image& image, const std::string& what)
{
  for(const TextBox& b : image.labels)
  {
    EXPECT_GE(b.x0, 0) << what << ": '" << b.text << "'";
    EXPECT_LE(b.x1, int(image.width)) << what << ": '" << b.text << "'";
    EXPECT_GE(b.y0, 0) << what << ": '" << b.text << "'";
    EXPECT_LE(b.y1, int(image.height)) << what << ": '" << b.text << "'";
    EXPECT_LT(b.x0, b.x1) << what << ": '" << b.text << "'";
  }
}

// Two labels on one line keep a gap of at least half their height between
// them, so that "4.5" and "9 boxes per AO ray" do not read as "4.59 boxes".
void expectLabelsApart(const Image& image, const std::string& what)
{
  for(size_t i = 0; i < image.labels.size(); ++i)
    for(size_t j = i + 1; j < image.labels.size(); ++j)
    {
      const TextBox &a = image.labels[i], &b = image.labels[j];
      if(a.y1 <= b.y0 || b.y1 <= a.y0)
        continue;  // different lines
      const int gap = std::max(b.x0 - a.x1, a.x0 - b.x1);
      EXPECT_GE(gap, std::min(a.y1 - a.y0, b.y1 - b.y0) / 2) << what << ": '" << a.text << "' and '" << b.text << "'";
    }
}

}  // namespace

TEST(ColourBar, LabelsOnALineKeepApart)
{
  for(uint32_t width : {64u, 96u, 128u, 200u, 256u, 320u, 512u, 1024u})
    for(float top : {9.0f, 14.6f, 22.0f, 15778.0f})
    {
      const uint32_t     height = width * 3 / 4;
      std::vector<float> values(size_t(width) * height, 1.0f);
      const std::string  at = std::to_string(width) + " px, top " + std::to_string(top);
      for(bool clip : {false, true})
      {
        values[3]         = clip ? 2 * top : 1.0f;
        const Image image = heatmapImage(values, width, height, {top, "boxes per AO ray", "99th percentile"}, "t");
        expectLabelsApart(image, at);
        expectLabelsInside(image, at);
      }
    }
}

TEST(ColourMap, LightnessRisesMonotonically)
{
  // viridis from L* 15 to 91; the former rainbow rose to 84 and fell to 38.
  float previous = -1.0f;
  for(int k = 0; k <= 1000; ++k)
  {
    const float lightness = cieLightness(heatColour(float(k) / 1000.0f));
    EXPECT_GT(lightness, previous) << "t = " << float(k) / 1000.0f;
    previous = lightness;
  }
  EXPECT_NEAR(cieLightness(heatColour(0.0f)), 14.9f, 0.5f);
  EXPECT_NEAR(cieLightness(heatColour(1.0f)), 90.9f, 0.5f);
  // Known L*: black 0, white 100, sRGB mid grey 0.5 is 53.4.
  EXPECT_NEAR(cieLightness({0, 0, 0}), 0.0f, 1e-3f);
  EXPECT_NEAR(cieLightness({1, 1, 1}), 100.0f, 1e-3f);
  EXPECT_NEAR(cieLightness({0.5f, 0.5f, 0.5f}), 53.39f, 0.05f);
  // Out of range and NaN clamp to the ends.
  EXPECT_EQ(heatColour(-1.0f), heatColour(0.0f));
  EXPECT_EQ(heatColour(2.0f), heatColour(1.0f));
  EXPECT_EQ(heatColour(std::nanf("")), heatColour(0.0f));
}

TEST(ColourBar, LabelsFitAndSayWhenTheScaleClips)
{
  for(uint32_t width : {64u, 96u, 256u, 1024u})
  {
    const uint32_t     height = width * 3 / 4;
    std::vector<float> values(size_t(width) * height, 100.0f);
    const HeatScale    scale{5120.0f, "cycles", "99th percentile of all methods but index"};
    const Image        within = heatmapImage(values, width, height, scale, "trace time per pixel, two-level");
    const std::string  at     = std::to_string(width) + " px";
    expectLabelsInside(within, at);
    EXPECT_FALSE(anyLabelContains(within, ">="));
    EXPECT_FALSE(anyLabelContains(within, "above"));
    values[7]          = 5121.0f;  // one pixel above the top
    const Image beyond = heatmapImage(values, width, height, scale, "trace time per pixel, two-level");
    expectLabelsInside(beyond, at);
    if(width >= 256)  // room for the labels at a readable size
    {
      EXPECT_TRUE(anyLabelContains(within, "5120 cycles")) << at;  // whole numbers, not 5.12e+03
      EXPECT_TRUE(anyLabelContains(beyond, ">= 5120 cycles")) << at;
      EXPECT_TRUE(anyLabelContains(beyond, "above 5120")) << at;
      EXPECT_TRUE(anyLabelContains(beyond, "trace time per pixel")) << at;
    }
  }
}

TEST(ColourBar, TheSheetKeepsEveryLabelInside)
{
  const uint32_t        w = 120, h = 90;
  std::vector<float>    values(size_t(w) * h, 3.0f);
  std::vector<SheetRow> rows{
      {"flat\n(no clusters)", {blankCell(w, h, "n/a: flat has no clusters"), heatmapImage(values, w, h, {}, "x")}},
      {"a method with a long name that a narrow column must shrink\n625 clusters",
       {titledImage(Image(w, h), "clusters, one colour each"), heatmapImage(values, w, h, {2.0f, "boxes", ""}, "y")}}};
  const Image sheet = comparisonSheet(rows, {"clusters, with a column title longer than its column", "visits"});
  expectLabelsInside(sheet, "sheet");
  EXPECT_TRUE(anyLabelContains(sheet, "n/a"));
  EXPECT_TRUE(anyLabelContains(sheet, ">= 2 boxes"));  // the cell's labels move with it
  // A cell's labels stay within its own column.
  for(const TextBox& b : sheet.labels)
  {
    if(b.text.find("column title") != std::string::npos)
    {
      EXPECT_LE(b.x1, int(240 + w));
    }
  }
}

TEST(SharedScale, LeavesOutAMapFarAboveTheOthers)
{
  const std::vector<float> low(100, 2.0f), mid(100, 8.0f), far(100, 500.0f);
  // 500 is more than 10 times 2: index is left out and clips.
  SharedScale s = sharedScale({{"clusterlib", &low}, {"morton", &mid}, {"index", &far}});
  EXPECT_EQ(s.offScale, std::vector<std::string>{"index"});
  EXPECT_FLOAT_EQ(s.max, 8.0f);
  EXPECT_EQ(s.note, "99th percentile of all methods but index");
  // Within 10 times: all pooled.
  s = sharedScale({{"clusterlib", &low}, {"morton", &mid}});
  EXPECT_TRUE(s.offScale.empty());
  EXPECT_FLOAT_EQ(s.max, 8.0f);
  EXPECT_EQ(s.note, "99th percentile of all methods");
  s = sharedScale({{"a", &low}, {"b", &far}, {"c", &far}});
  EXPECT_EQ(s.note, "99th percentile of all methods but b and c");
}
