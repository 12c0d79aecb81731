/* Proves that nvcluster.h is C (this file is compiled as C99) and that the
   library builds clusters through it. */
#include <nvcluster/nvcluster.h>

#include <stdio.h>
#include <string.h>

#if defined(NVCLUSTER_BUILDER_COMPILING)
#error NVCLUSTER_BUILDER_COMPILING leaked out of the library build
#endif

int main(void)
{
  nvcluster_ContextCreateInfo info   = nvcluster_defaultContextCreateInfo();
  nvcluster_Config            config = nvcluster_defaultConfig();
  nvcluster_Context           context;
  nvcluster_AABB              boxes[4];
  nvcluster_Vec3f             centroids[4];
  nvcluster_Range             ranges[4];
  uint32_t                    items[4];
  nvcluster_Input             input;
  nvcluster_OutputClusters    output;
  nvcluster_Counts            counts;
  int                         i;

  if(config.costOverlap != 0.1f || config.maxClusterVertices != ~0u || config.itemVertexCount != 3u)
  {
    printf("nvcluster_defaultConfig() does not list every field in order\n");
    return 1;
  }
  /* Four unit boxes: two near x = 0, two near x = 10. */
  for(i = 0; i < 4; ++i)
  {
    float x             = (i % 2 == 0 ? 0.0f : 10.0f) + (float)(i / 2);
    boxes[i].bboxMin[0] = x;
    boxes[i].bboxMin[1] = 0.0f;
    boxes[i].bboxMin[2] = 0.0f;
    boxes[i].bboxMax[0] = x + 1.0f;
    boxes[i].bboxMax[1] = 1.0f;
    boxes[i].bboxMax[2] = 1.0f;
    centroids[i].x      = x + 0.5f;
    centroids[i].y      = 0.5f;
    centroids[i].z      = 0.5f;
  }
  config.minClusterSize = 2;
  config.maxClusterSize = 2;
  if(nvclusterCreateContext(&info, &context) != NVCLUSTER_SUCCESS)
    return 1;
  if(nvclusterGetRequirements(context, &config, 4, &counts) != NVCLUSTER_SUCCESS || counts.clusterCount != 2)
    return 1;
  input.itemBoundingBoxes     = boxes;
  input.itemCentroids         = centroids;
  input.itemCount             = 4;
  input.itemConnectionRanges  = NULL;
  input.connectionTargetItems = NULL;
  input.connectionWeights     = NULL;
  input.connectionVertexBits  = NULL;
  input.connectionCount       = 0;
  input.itemVertices          = NULL;
  input.vertexCount           = 0;
  output.clusterItemRanges    = ranges;
  output.items                = items;
  output.clusterCount         = 4;
  output.itemCount            = 4;
  if(nvclusterBuild(context, &config, &input, &output) != NVCLUSTER_SUCCESS)
    return 1;
  /* Items 0 and 2 (x = 0..2) form one cluster, 1 and 3 the other. */
  if(output.clusterCount != 2 || items[0] != 0 || items[1] != 2 || items[2] != 1 || items[3] != 3)
  {
    printf("unexpected clusters\n");
    return 1;
  }
  /* In C an enum holds any int: one past the last code has the fixed string. */
  if(strcmp(nvclusterResultString((nvcluster_Result)((int)NVCLUSTER_ERROR_INVALID_COST + 1)),
            "<invalid nvcluster_Result>") != 0)
  {
    printf("unexpected string for an unknown result\n");
    return 1;
  }
  printf("%s\n", nvclusterResultString(nvclusterDestroyContext(context)));
  return 0;
}
