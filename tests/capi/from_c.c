/* The C API from a C program, as the README shows it: a stroke of sand poured into a small
 * world lands on its floor. Exits 0 if it did, 1 with a message if not. */
#include <stdio.h>

#include "sandfall/sandfall.h"

int main(void) {
  sf_materials* m = sf_materials_default();
  sf_world_def def = sf_default_world_def();
  def.width = 300;
  def.height = 200;
  sf_world* w = NULL;
  if (sf_world_create(m, &def, &w) != SF_OK) {
    fprintf(stderr, "from_c: %s\n", sf_last_error());
    return 1;
  }
  const int sand = sf_materials_find(m, "sand");
  sf_brush brush = {.radius = 6, .square = 0, .density = 0.6f, .only_over = -1};
  sf_world_begin_stroke(w);
  sf_world_line(w, 100, 40, 200, 40, sand, &brush);
  sf_world_step(w, 240);
  const uint8_t* rgba = sf_world_render(w, SF_VIEW_MATERIALS);
  int on_floor = 0;
  for (int x = 100; x <= 200; ++x) on_floor += sf_world_material_at(w, x, 199) == sand;
  const int ok = rgba != NULL && on_floor > 90 && sf_world_material_at(w, 150, 40) == 0;
  if (!ok) fprintf(stderr, "from_c: %d of 101 floor cells under the stroke hold sand\n", on_floor);
  sf_world_free(w);
  sf_materials_free(m);
  return ok ? 0 : 1;
}
