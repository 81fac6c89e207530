#include "twin/render/scene_markers.h"

namespace ddp::twin::render {

int AppendPolylines(const std::vector<Polyline>& lines, float width_scale, mjvScene* scene) {
  int dropped = 0;
  for (const Polyline& line : lines) {
    const float rgba[4] = {line.colour.r, line.colour.g, line.colour.b, line.colour.a};
    for (size_t i = 1; i < line.xy.size(); ++i) {
      if (scene->ngeom >= scene->maxgeom) {
        ++dropped;
        continue;
      }
      mjvGeom* g = scene->geoms + scene->ngeom++;
      mjv_initGeom(g, mjGEOM_LINE, nullptr, nullptr, nullptr, rgba);
      g->category = mjCAT_DECOR;
      g->objtype = mjOBJ_UNKNOWN;
      g->objid = -1;
      g->segid = -1;
      g->emission = 1.0f;  // the colour as given, whatever the light
      mjv_makeConnector(g, mjGEOM_LINE, line.width_px * width_scale, line.xy[i - 1][0],
                        line.xy[i - 1][1], line.z, line.xy[i][0], line.xy[i][1], line.z);
    }
  }
  return dropped;
}

}  // namespace ddp::twin::render
