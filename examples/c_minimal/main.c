/* c_minimal: open a compiled project (`hrt convert EXPORT -o game.hrt`), play a clip for one
 * second at 60 Hz, print its events and what there is to draw. It needs the runtime alone
 * (libhrt_runtime): no XML, no archives.   usage: c_minimal PROJECT.hrt [CLIP] */
#include <hrt/hrt.h>

#include <stdio.h>

static int check(hrt_status status, const char* what) {
  if (status != HRT_OK) fprintf(stderr, "c_minimal: %s: %s: %s\n", what, hrt_status_name(status), hrt_last_error());
  return status == HRT_OK;
}

int main(int argc, char** argv) {
  hrt_project* project = NULL;
  hrt_instance* instance = NULL;
  hrt_clip_info info;
  hrt_draw_data draw;
  hrt_bounds bounds;
  const char* clip = NULL;
  uint32_t clips = 0, i;
  int step, ok = 0;

  if (argc < 2) {
    fprintf(stderr, "usage: c_minimal PROJECT.hrt [CLIP]\n");
    return 2;
  }
  if (!check(hrt_project_open(argv[1], &project), "open")) return 1;
  check(hrt_project_clip_count(project, &clips), "clip count");
  for (i = 0; i < clips; ++i) {
    if (!check(hrt_project_clip_info(project, i, &info), "clip info")) goto done;
    printf("clip %s: %s, %g frames\n", info.name, info.kind == HRT_CLIP_PROPS ? "props" : "stage", info.length);
    if (!clip && info.kind == HRT_CLIP_STAGE) clip = info.name;
  }
  if (argc > 2) clip = argv[2];
  if (!clip) goto done;

  if (!check(hrt_instance_create(project, &instance), "create instance")) goto done;
  if (!check(hrt_instance_play(instance, clip, NULL), "play")) goto done;
  for (step = 0; step < 60; ++step) {
    const hrt_event* events = NULL;
    size_t count = 0, k;
    if (!check(hrt_instance_update(instance, 1.0 / 60.0, &events, &count), "update")) goto done;
    for (k = 0; k < count; ++k) {
      const hrt_event* e = &events[k];
      if (e->type == HRT_EVENT_SOUND) {
        printf("step %d: sound %s at frame %g (%s)\n", step, e->sound_name, e->frame,
               e->sound_path ? e->sound_path : "no file");
      } else {
        printf("step %d: event %d of %s at frame %g\n", step, (int)e->type, e->clip_name, e->frame);
      }
    }
  }
  if (!check(hrt_instance_draw_data(instance, &draw), "draw data")) goto done;
  if (!check(hrt_instance_bounds(instance, &bounds), "bounds")) goto done;
  printf("draw: %u vertices, %u triangles, %u batches; bounds %.1f %.1f %.1f %.1f\n", (unsigned)draw.vertex_count,
         (unsigned)(draw.index_count / 3), (unsigned)draw.batch_count, bounds.x0, bounds.y0, bounds.x1, bounds.y1);
  ok = 1;

done:
  if (instance) hrt_instance_destroy(instance);
  hrt_project_release(project);
  return ok ? 0 : 1;
}
