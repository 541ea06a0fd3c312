/* The C API (capi/hrt.h), exercised from C99 on the demo export (examples/demo).
 *
 *   capi_test CASE DEMO_FOLDER DEMO_TBG DEMO_HRT
 *
 * Each CASE is one CTest test (tests/capi/CMakeLists.txt). The .tbg and .hrt are made from the
 * demo folder at build time. */
#include <hrt/hrt.h>
#include <hrt/hrt_import.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures = 0;

#define CHECK(cond)                                                                                      \
  do {                                                                                                   \
    if (!(cond)) {                                                                                       \
      fprintf(stderr, "%s:%d: CHECK(%s) failed (last error: %s)\n", __FILE__, __LINE__, #cond,          \
              hrt_last_error());                                                                         \
      ++failures;                                                                                        \
    }                                                                                                    \
  } while (0)

#define CHECK_STATUS(call, expected)                                                                     \
  do {                                                                                                   \
    hrt_status got_ = (call);                                                                            \
    if (got_ != (expected)) {                                                                            \
      fprintf(stderr, "%s:%d: %s gave %s, expected %s (last error: %s)\n", __FILE__, __LINE__, #call,    \
              hrt_status_name(got_), hrt_status_name(expected), hrt_last_error());                       \
      ++failures;                                                                                        \
    }                                                                                                    \
  } while (0)

#define CHECK_OK(call) CHECK_STATUS(call, HRT_OK)

/* A failed call must leave a message. */
#define CHECK_FAILS(call, expected)                                                                      \
  do {                                                                                                   \
    hrt_clear_error();                                                                                   \
    CHECK_STATUS(call, expected);                                                                        \
    CHECK(hrt_last_error()[0] != '\0');                                                                  \
  } while (0)

#define REQUIRE(cond)                                                                                    \
  do {                                                                                                   \
    if (!(cond)) {                                                                                       \
      fprintf(stderr, "%s:%d: REQUIRE(%s) failed (last error: %s)\n", __FILE__, __LINE__, #cond,        \
              hrt_last_error());                                                                         \
      exit(1);                                                                                           \
    }                                                                                                    \
  } while (0)

static const char* demo_folder;
static const char* demo_tbg;
static const char* demo_hrt;

static int ends_with(const char* s, const char* suffix) {
  size_t n = strlen(s), m = strlen(suffix);
  return n >= m && strcmp(s + n - m, suffix) == 0;
}

static int file_exists(const char* path) {
  FILE* f = fopen(path, "rb");
  if (!f) return 0;
  fclose(f);
  return 1;
}

/* The runtime opens the .hrt; exports go through the importer. */
static hrt_project* open_demo(const char* path) {
  hrt_project* project = NULL;
  if (ends_with(path, ".hrt")) {
    REQUIRE(hrt_project_open(path, &project) == HRT_OK && project != NULL);
  } else {
    REQUIRE(hrt_import_open(path, NULL, &project) == HRT_OK && project != NULL);
  }
  return project;
}

static uint32_t clip_index(const hrt_project* project, const char* name) {
  uint32_t clip = HRT_NO_INDEX;
  REQUIRE(hrt_project_find_clip(project, name, &clip) == HRT_OK);
  return clip;
}

/* Updates in steps of 1/60 s for `seconds`, counting events of each type; the time of the first
 * event of `watch` (seconds since the first step began) goes to *watch_time when not null. */
typedef struct {
  int count[5];
  double first_time[5];
  uint32_t last_clip[5];
} event_log;

static double advance(hrt_instance* instance, double seconds, double clock, event_log* log) {
  const double step = 1.0 / 60.0;
  const int steps = (int)(seconds * 60.0 + 0.5);
  int i;
  size_t k;
  for (i = 0; i < steps; ++i) {
    const hrt_event* events = NULL;
    size_t count = 0;
    CHECK_OK(hrt_instance_update(instance, step, &events, &count));
    clock += step;
    for (k = 0; k < count; ++k) {
      const hrt_event* e = &events[k];
      CHECK(e->type >= HRT_EVENT_CLIP_STARTED && e->type <= HRT_EVENT_MARKER);
      CHECK(e->seconds_ago >= 0 && e->seconds_ago <= step + 1e-9);
      CHECK(e->clip_name != NULL && e->clip_name[0] != '\0');
      if (log && e->type >= 0 && e->type < 5) {
        if (log->count[e->type]++ == 0) log->first_time[e->type] = clock - e->seconds_ago;
        log->last_clip[e->type] = e->clip;
      }
    }
  }
  return clock;
}

/* ---- cases ----------------------------------------------------------------------------------- */

static void test_errors(void) {
  hrt_project* project = NULL;
  hrt_instance* instance = NULL;
  uint32_t u = 0;
  int32_t i32 = 0;
  double d = 0;
  const char* s = NULL;
  hrt_clip_info clip_info;
  hrt_play_options options;
  hrt_draw_data draw;
  hrt_bounds bounds;
  hrt_locator locator;
  const hrt_event* events = NULL;
  size_t count = 0;
  char not_export[4096]; /* a file that exists and is no export at all: the demo's README */
  snprintf(not_export, sizeof not_export, "%s/README.md", demo_folder);
  const hrt_point* points = NULL;
  hrt_node_hit hit;
  const hrt_joint* joints = NULL;
  const hrt_bone* bones = NULL;

  CHECK(strcmp(hrt_status_name(HRT_OK), "HRT_OK") == 0);
  CHECK(strcmp(hrt_status_name(HRT_ERROR_NOT_FOUND), "HRT_ERROR_NOT_FOUND") == 0);
  CHECK(hrt_status_name(12345) != NULL);
  CHECK_OK(hrt_version(&u));
  CHECK(u == HRT_VERSION_MAJOR * 10000u + HRT_VERSION_MINOR * 100u + HRT_VERSION_PATCH);
  CHECK_FAILS(hrt_version(NULL), HRT_ERROR_INVALID_ARGUMENT);

  /* Bad paths: a load error naming the problem, and no project. */
  project = (hrt_project*)&u; /* must be reset to null */
  CHECK_FAILS(hrt_project_open("/nonexistent/hrt/export", &project), HRT_ERROR_NOT_FOUND);
  CHECK(project == NULL);
  CHECK(strstr(hrt_last_error(), "nonexistent") != NULL);
  CHECK_FAILS(hrt_project_open(demo_folder, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_open(NULL, &project), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_open("", &project), HRT_ERROR_NOT_FOUND);
  /* A file that is no export at all (the path of this source file need not exist where the test
   * runs: that is HRT_ERROR_NOT_FOUND). */
  CHECK_FAILS(hrt_project_open(not_export, &project), HRT_ERROR_UNSUPPORTED);
  /* Exports are the importer's: the runtime says so and where to go. */
  CHECK_FAILS(hrt_project_open(demo_folder, &project), HRT_ERROR_UNSUPPORTED);
  CHECK(project == NULL && strstr(hrt_last_error(), "hrt_import_open") != NULL && strstr(hrt_last_error(), "hrt convert") != NULL);
  CHECK_FAILS(hrt_project_open_with(demo_tbg, NULL, &project), HRT_ERROR_UNSUPPORTED);
  CHECK(strstr(hrt_last_error(), demo_tbg) != NULL && strstr(hrt_last_error(), "archive") != NULL);
  CHECK(strcmp(hrt_status_name(HRT_ERROR_UNSUPPORTED), "HRT_ERROR_UNSUPPORTED") == 0);
  CHECK_FAILS(hrt_import_open("/nonexistent/hrt/export", NULL, &project), HRT_ERROR_NOT_FOUND);
  CHECK(project == NULL && strstr(hrt_last_error(), "nonexistent") != NULL);
  CHECK_FAILS(hrt_import_open(NULL, NULL, &project), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_import_open(demo_folder, NULL, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_import_open(not_export, NULL, &project), HRT_ERROR_UNSUPPORTED);

  /* Null handles, for every function that takes one. */
  CHECK_FAILS(hrt_project_retain(NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_release(NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_warning_count(NULL, &u), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_warning(NULL, 0, &s), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_clip_count(NULL, &u), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_clip_info(NULL, 0, &clip_info), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_find_clip(NULL, "Hop_Idle", &u), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_prop_name(NULL, 0, 0, &s), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_anchor(NULL, 0, 0, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_sound(NULL, 0, 0, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_meta(NULL, 0, 0, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_skin_group(NULL, 0, 0, &s), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_skin(NULL, 0, 0, &s), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_sheet_count(NULL, &u), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_sheet_info(NULL, 0, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_sheet_pixels(NULL, 0, NULL, 0, &i32, &i32), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_clip_bounds(NULL, 0, NULL, &bounds), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_create(NULL, &instance), HRT_ERROR_INVALID_ARGUMENT);
  CHECK(instance == NULL);
  CHECK_FAILS(hrt_instance_destroy(NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_project(NULL, &project), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_play_options_default(NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_draw_settings_default(NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_play(NULL, "Hop_Idle", NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_queue(NULL, "Hop_Idle", NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_clear_queue(NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_crossfade(NULL, "Hop_Idle", 0.5, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_seek(NULL, 1), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_set_speed(NULL, 1), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_set_paused(NULL, 1), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_set_default_frame_rate(NULL, 24), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_add_marker(NULL, "Hop_Idle", 1, 1), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_clear_markers(NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_update(NULL, 0.1, &events, &count), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_clip(NULL, &u), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_frame(NULL, &d), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_frame_rate(NULL, &d), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_playing(NULL, &i32), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_paused(NULL, &i32), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_crossfading(NULL, &i32), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_set_resolution(NULL, "hd"), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_set_skin(NULL, "g", "s"), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_set_draw_settings(NULL, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_draw_data(NULL, &draw), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_locator(NULL, "Hop_Hand_R", &locator), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_anchor_count(NULL, &u), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_anchor(NULL, 0, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_meta_value(NULL, "loop", NULL, &s), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_attach_prop(NULL, "Hop_Props", "Hop_Balloon", "Hop_Hand_R", NULL, &u),
              HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_play_prop(NULL, 0, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_detach_prop(NULL, 0), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_prop_shown(NULL, 0, &i32), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_bounds(NULL, &bounds), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_convex_hull(NULL, &points, &count), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_outline_polygons(NULL, &u), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_outline_polygon(NULL, 0, &points, &count), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_node_at(NULL, 0, 0, &hit), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_skeleton(NULL, &joints, &count), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_bones(NULL, &bones, &count), HRT_ERROR_INVALID_ARGUMENT);

  /* Null out-pointers and names, unknown names and indices, bad values, on live handles. */
  project = open_demo(demo_folder);
  CHECK_FAILS(hrt_project_clip_count(project, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_find_clip(project, NULL, &u), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_find_clip(project, "Hop_Dance", &u), HRT_ERROR_NOT_FOUND);
  CHECK(strstr(hrt_last_error(), "Hop_Dance") != NULL);
  CHECK_FAILS(hrt_project_clip_info(project, 4, &clip_info), HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_project_clip_info(project, HRT_NO_INDEX, &clip_info), HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_project_anchor(project, clip_index(project, "Hop_Idle"), 1, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_prop_name(project, clip_index(project, "Hop_Props"), 1, &s), HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_project_sound(project, clip_index(project, "Hop_Idle"), 0, &(hrt_sound_info){0}),
              HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_project_sheet_info(project, 99, &(hrt_sheet_info){0}), HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_project_sheet_pixels(project, 99, NULL, 0, &i32, &i32), HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_project_clip_bounds(project, clip_index(project, "Hop_Props"), NULL, &bounds),
              HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_warning(project, 1000, &s), HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_instance_create(project, NULL), HRT_ERROR_INVALID_ARGUMENT);

  REQUIRE(hrt_instance_create(project, &instance) == HRT_OK);
  /* Before any play: no clip, nothing to draw or ask. */
  CHECK_OK(hrt_instance_clip(instance, &u));
  CHECK(u == HRT_NO_INDEX);
  CHECK_OK(hrt_instance_playing(instance, &i32));
  CHECK(i32 == 0);
  CHECK_FAILS(hrt_instance_draw_data(instance, &draw), HRT_ERROR_STATE);
  CHECK_FAILS(hrt_instance_seek(instance, 3), HRT_ERROR_STATE);
  CHECK_FAILS(hrt_instance_locator(instance, "Hop_Hand_R", &locator), HRT_ERROR_STATE);
  CHECK_FAILS(hrt_instance_bounds(instance, &bounds), HRT_ERROR_STATE);
  CHECK_FAILS(hrt_instance_node_at(instance, 0, 0, &hit), HRT_ERROR_STATE);
  CHECK_FAILS(hrt_instance_skeleton(instance, &joints, &count), HRT_ERROR_STATE);
  CHECK_FAILS(hrt_instance_bones(instance, &bones, &count), HRT_ERROR_STATE);

  CHECK_FAILS(hrt_instance_play(instance, "Hop_Dance", NULL), HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_instance_play(instance, NULL, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_play(instance, "Hop_Props", NULL), HRT_ERROR_INVALID_ARGUMENT); /* a props clip */
  CHECK_FAILS(hrt_instance_queue(instance, "Hop_Dance", NULL), HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_instance_crossfade(instance, "Hop_Dance", 0.2, NULL), HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_instance_crossfade(instance, "Hop_Walk", -1, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_add_marker(instance, "Hop_Dance", 1, 1), HRT_ERROR_NOT_FOUND);
  CHECK_OK(hrt_play_options_default(&options));
  options.mode = 17;
  CHECK_FAILS(hrt_instance_play(instance, "Hop_Idle", &options), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_OK(hrt_play_options_default(&options));
  options.first_frame = 12;
  options.last_frame = 3; /* inverted range */
  CHECK_FAILS(hrt_instance_play(instance, "Hop_Idle", &options), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_OK(hrt_play_options_default(&options));
  options.speed = NAN;
  CHECK_FAILS(hrt_instance_play(instance, "Hop_Idle", &options), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_set_speed(instance, INFINITY), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_set_default_frame_rate(instance, 0), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_update(instance, -1, &events, &count), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_update(instance, NAN, &events, &count), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_update(instance, 0.1, NULL, &count), HRT_ERROR_INVALID_ARGUMENT);

  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", NULL));
  CHECK_OK(hrt_instance_update(instance, 0, &events, &count));
  CHECK_FAILS(hrt_instance_seek(instance, NAN), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_crossfade(instance, "Hop_Props", 0.2, NULL), HRT_ERROR_INVALID_ARGUMENT); /* other skeleton */
  CHECK_FAILS(hrt_instance_locator(instance, "Hop_Tail", &locator), HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_instance_locator(instance, NULL, &locator), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_anchor(instance, 5, &(hrt_anchor_info){0}), HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_instance_meta_value(instance, NULL, NULL, &s), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_set_resolution(instance, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_set_skin(instance, "NoGroup", "NoSkin"), HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_instance_set_skin(instance, NULL, ""), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_set_draw_settings(instance, &(hrt_draw_settings){0, {1, 1, 1, 1}}),
              HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_set_draw_settings(instance, &(hrt_draw_settings){20, {1, NAN, 1, 1}}),
              HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_outline_polygon(instance, 1000, &points, &count), HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_instance_node_at(instance, NAN, 0, &hit), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_node_at(instance, 0, 0, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_skeleton(instance, NULL, &count), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_bones(instance, &bones, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_attach_prop(instance, "Hop_Dance", "Hop_Balloon", "Hop_Hand_R", NULL, &u),
              HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_instance_attach_prop(instance, "Hop_Idle", "Hop_Balloon", "Hop_Hand_R", NULL, &u),
              HRT_ERROR_INVALID_ARGUMENT); /* a stage clip */
  CHECK_FAILS(hrt_instance_attach_prop(instance, "Hop_Props", "Hop_Kite", "Hop_Hand_R", NULL, &u), HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_instance_attach_prop(instance, "Hop_Props", "Hop_Balloon", NULL, NULL, &u),
              HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_play_prop(instance, 42, NULL), HRT_ERROR_NOT_FOUND);
  CHECK_FAILS(hrt_instance_detach_prop(instance, 42), HRT_ERROR_NOT_FOUND);
  CHECK_OK(hrt_instance_destroy(instance));
  CHECK_OK(hrt_project_release(project));
}

static void test_project(const char* path) {
  hrt_project* project = open_demo(path);
  uint32_t clips = 0, sheets = 0, warnings = 0, i, hd = HRT_NO_INDEX, sd = HRT_NO_INDEX;
  hrt_clip_info info;
  const char* s = NULL;
  hrt_anchor_info anchor;
  hrt_sound_info sound;
  hrt_meta_info meta;
  hrt_bounds bounds;
  static const char* names[4] = {"Hop_Idle", "Hop_Walk", "Hop_Wave", "Hop_Props"};
  static const float lengths[4] = {24, 16, 20, 24};

  CHECK_OK(hrt_project_warning_count(project, &warnings));
  for (i = 0; i < warnings; ++i) {
    CHECK_OK(hrt_project_warning(project, i, &s));
    CHECK(s != NULL && s[0] != '\0');
  }
  CHECK_OK(hrt_project_clip_count(project, &clips));
  CHECK(clips == 4);
  for (i = 0; i < clips && i < 4; ++i) {
    CHECK_OK(hrt_project_clip_info(project, i, &info));
    CHECK(strcmp(info.name, names[i]) == 0);
    CHECK(info.kind == (i == 3 ? HRT_CLIP_PROPS : HRT_CLIP_STAGE));
    CHECK(info.length == lengths[i]);
    CHECK(info.frame_rate == 0); /* the demo names no play@framerate */
    CHECK(info.play_count == 1);
    CHECK(info.anchor_count == (i == 3 ? 0u : 1u));
    CHECK(info.sound_count == (i == 1 ? 1u : 0u));
    CHECK(info.meta_count == (i == 3 ? 0u : 2u));
    CHECK(info.skin_group_count == 0 && info.skin_count == 0);
    CHECK(clip_index(project, names[i]) == i);
  }

  CHECK_OK(hrt_project_prop_name(project, clip_index(project, "Hop_Props"), 0, &s));
  CHECK(strcmp(s, "Hop_Balloon") == 0);
  CHECK_OK(hrt_project_anchor(project, clip_index(project, "Hop_Walk"), 0, &anchor));
  CHECK(strcmp(anchor.node, "Hop_Hand_R") == 0 && strcmp(anchor.play, "play_Hop") == 0);

  CHECK_OK(hrt_project_sound(project, clip_index(project, "Hop_Walk"), 0, &sound));
  CHECK(strcmp(sound.name, "hop.wav") == 0);
  CHECK(sound.time == 5);
  if (path == demo_tbg) {
    CHECK(sound.path == NULL); /* inside the archive: no file on disk */
  } else {
    CHECK(sound.path != NULL && ends_with(sound.path, "audio/hop.wav") && file_exists(sound.path));
  }

  /* The sound's bytes, from the folder, inside the archive, or beside the .hrt alike. */
  {
    size_t size = 0, again = 0;
    uint8_t* wav;
    CHECK_FAILS(hrt_project_read_file(project, "audio/hop.wav", NULL, 0, &size), HRT_ERROR_BUFFER_TOO_SMALL);
    CHECK(size > 44);
    wav = (uint8_t*)malloc(size);
    CHECK_OK(hrt_project_read_file(project, "audio/hop.wav", wav, size, &again));
    CHECK(again == size && memcmp(wav, "RIFF", 4) == 0 && memcmp(wav + 8, "WAVE", 4) == 0);
    free(wav);
    CHECK_FAILS(hrt_project_read_file(project, "audio/none.wav", NULL, 0, &size), HRT_ERROR_NOT_FOUND);
    CHECK(strstr(hrt_last_error(), "audio/none.wav") != NULL);
    CHECK_FAILS(hrt_project_read_file(project, "../demo/stage.xml", NULL, 0, &size), HRT_ERROR_INVALID_ARGUMENT);
    CHECK_FAILS(hrt_project_read_file(project, "/etc/passwd", NULL, 0, &size), HRT_ERROR_INVALID_ARGUMENT);
    CHECK_FAILS(hrt_project_read_file(project, NULL, NULL, 0, &size), HRT_ERROR_INVALID_ARGUMENT);
    CHECK_FAILS(hrt_project_read_file(project, "audio/hop.wav", NULL, 0, NULL), HRT_ERROR_INVALID_ARGUMENT);
  }

  CHECK_OK(hrt_project_meta(project, clip_index(project, "Hop_Idle"), 1, &meta));
  CHECK(strcmp(meta.name, "hitbox") == 0 && strcmp(meta.value, "-120,-200,120,220") == 0);
  CHECK(strcmp(meta.node, "Hop_Body") == 0 && strcmp(meta.play, "") == 0);
  CHECK_OK(hrt_project_meta(project, clip_index(project, "Hop_Walk"), 1, &meta));
  CHECK(strcmp(meta.name, "footstep") == 0 && strcmp(meta.play, "play_Hop") == 0);
  CHECK_STATUS(hrt_project_skin_group(project, 0, 0, &s), HRT_ERROR_NOT_FOUND);
  CHECK_STATUS(hrt_project_skin(project, 0, 0, &s), HRT_ERROR_NOT_FOUND);

  /* Textures: sheet `demo` at hd (1024×512) and sd (512×256). */
  CHECK_OK(hrt_project_sheet_count(project, &sheets));
  CHECK(sheets == 2);
  for (i = 0; i < sheets; ++i) {
    hrt_sheet_info sheet;
    int32_t w = 0, h = 0;
    uint8_t* pixels;
    size_t k, opaque = 0;
    CHECK_OK(hrt_project_sheet_info(project, i, &sheet));
    CHECK(strcmp(sheet.name, "demo") == 0);
    if (strcmp(sheet.resolution, "hd") == 0) hd = i;
    if (strcmp(sheet.resolution, "sd") == 0) sd = i;
    if (path == demo_folder) {
      CHECK(sheet.file_path != NULL && file_exists(sheet.file_path) && ends_with(sheet.file_path, ".png"));
    }
    if (path == demo_tbg) CHECK(sheet.file_path == NULL);
    CHECK(sheet.png == NULL && sheet.png_size == 0); /* nothing is embedded */
    /* Pixels from any source: ask the size, then decode. */
    CHECK_STATUS(hrt_project_sheet_pixels(project, i, NULL, 0, &w, &h), HRT_ERROR_BUFFER_TOO_SMALL);
    CHECK(w == sheet.width && h == sheet.height);
    pixels = (uint8_t*)malloc((size_t)w * (size_t)h * 4);
    REQUIRE(pixels != NULL);
    CHECK_STATUS(hrt_project_sheet_pixels(project, i, pixels, (size_t)w * (size_t)h * 4 - 1, &w, &h),
                 HRT_ERROR_BUFFER_TOO_SMALL);
    CHECK_OK(hrt_project_sheet_pixels(project, i, pixels, (size_t)w * (size_t)h * 4, &w, &h));
    for (k = 0; k < (size_t)w * (size_t)h; ++k) {
      const uint8_t* p = pixels + 4 * k;
      CHECK(p[0] <= p[3] && p[1] <= p[3] && p[2] <= p[3]); /* premultiplied */
      if (p[3] == 255) ++opaque;
      if (failures > 20) break;
    }
    CHECK(opaque > 1000); /* the sprites are there, not an empty image */
    free(pixels);
  }
  REQUIRE(hd != HRT_NO_INDEX && sd != HRT_NO_INDEX);
  {
    hrt_sheet_info a, b;
    CHECK_OK(hrt_project_sheet_info(project, hd, &a));
    CHECK_OK(hrt_project_sheet_info(project, sd, &b));
    CHECK(a.width == 1024 && a.height == 512 && b.width == 512 && b.height == 256);
  }

  /* Hop stands on y = −200 and reaches about +220 (examples/demo/README.md). */
  CHECK_OK(hrt_project_clip_bounds(project, clip_index(project, "Hop_Idle"), NULL, &bounds));
  CHECK(!bounds.empty);
  CHECK(bounds.x0 < -100 && bounds.x1 > 100 && bounds.x0 > -400 && bounds.x1 < 400);
  CHECK(bounds.y0 < -180 && bounds.y0 > -300 && bounds.y1 > 200 && bounds.y1 < 300);
  {
    hrt_bounds sd_bounds;
    CHECK_OK(hrt_project_clip_bounds(project, clip_index(project, "Hop_Idle"), "sd", &sd_bounds));
    CHECK(fabs(sd_bounds.x0 - bounds.x0) < 4 && fabs(sd_bounds.y1 - bounds.y1) < 4); /* same world box */
  }

  /* Refcount: one more reference, released twice, frees it (leak-checked under ASan). */
  CHECK_OK(hrt_project_retain(project));
  CHECK_OK(hrt_project_release(project));
  CHECK_OK(hrt_project_clip_count(project, &clips));
  CHECK_OK(hrt_project_release(project));
}

static void test_events(void) {
  hrt_project* project = open_demo(demo_folder);
  hrt_instance* instance = NULL;
  event_log log;
  double clock = 0, frame = 0, fps = 0;
  const hrt_event* events = NULL;
  size_t count = 0, k;
  int32_t playing = 0;
  uint32_t clip = 0;
  hrt_play_options once;
  int found_sound = 0;

  REQUIRE(hrt_instance_create(project, &instance) == HRT_OK);
  /* Hop_Walk loops forever at 24 fps; hop.wav is at frame 5, reached (5 − 1) / 24 s in. */
  CHECK_OK(hrt_instance_play(instance, "Hop_Walk", NULL));
  CHECK_OK(hrt_instance_frame_rate(instance, &fps));
  CHECK(fps == 24);
  memset(&log, 0, sizeof log);
  clock = advance(instance, 1.9, 0, &log);
  CHECK(log.count[HRT_EVENT_CLIP_STARTED] == 1 && log.first_time[HRT_EVENT_CLIP_STARTED] < 1.0 / 60);
  CHECK(log.count[HRT_EVENT_SOUND] == 3); /* at 1/6, 1/6 + 2/3 and 1/6 + 4/3 s: once per pass */
  CHECK(fabs(log.first_time[HRT_EVENT_SOUND] - 4.0 / 24) < 1e-6);
  CHECK(log.count[HRT_EVENT_CLIP_LOOPED] == 2);
  CHECK(fabs(log.first_time[HRT_EVENT_CLIP_LOOPED] - 16.0 / 24) < 1e-6);
  CHECK(log.count[HRT_EVENT_CLIP_ENDED] == 0);
  CHECK(log.last_clip[HRT_EVENT_SOUND] == clip_index(project, "Hop_Walk"));
  CHECK_OK(hrt_instance_frame(instance, &frame));
  CHECK(fabs(frame - (1 + fmod(clock * 24, 16))) < 1e-6);

  /* The sound event itself, in one step that crosses frame 5. */
  CHECK_OK(hrt_instance_play(instance, "Hop_Walk", NULL));
  CHECK_OK(hrt_instance_update(instance, 0.25, &events, &count));
  for (k = 0; k < count; ++k) {
    if (events[k].type != HRT_EVENT_SOUND) {
      CHECK(events[k].sound_name == NULL && events[k].sound_path == NULL);
      continue;
    }
    ++found_sound;
    CHECK(events[k].frame == 5);
    CHECK(fabs(events[k].seconds_ago - (0.25 - 4.0 / 24)) < 1e-6);
    CHECK(strcmp(events[k].sound_name, "hop.wav") == 0);
    CHECK(events[k].sound_path != NULL && ends_with(events[k].sound_path, "audio/hop.wav"));
    CHECK(events[k].sound_offset == 0);
    CHECK(strcmp(events[k].clip_name, "Hop_Walk") == 0);
    CHECK(events[k].prop == HRT_NO_INDEX);
  }
  CHECK(found_sound == 1);
  CHECK(count >= 2 && events[0].type == HRT_EVENT_CLIP_STARTED);

  /* Once: Hop_Wave (20 frames) ends after 20/24 s and holds its end; the queued clip follows. */
  CHECK_OK(hrt_play_options_default(&once));
  once.mode = HRT_PLAY_ONCE;
  CHECK_OK(hrt_instance_play(instance, "Hop_Wave", &once));
  CHECK_OK(hrt_instance_queue(instance, "Hop_Idle", NULL));
  memset(&log, 0, sizeof log);
  clock = advance(instance, 1.0, 0, &log);
  CHECK(log.count[HRT_EVENT_CLIP_ENDED] == 1);
  CHECK(fabs(log.first_time[HRT_EVENT_CLIP_ENDED] - 20.0 / 24) < 1e-6);
  CHECK(log.count[HRT_EVENT_CLIP_STARTED] == 2);
  CHECK(log.last_clip[HRT_EVENT_CLIP_STARTED] == clip_index(project, "Hop_Idle"));
  CHECK_OK(hrt_instance_clip(instance, &clip));
  CHECK(clip == clip_index(project, "Hop_Idle"));
  CHECK_OK(hrt_instance_frame(instance, &frame));
  CHECK(fabs(frame - (1 + (1.0 - 20.0 / 24) * 24)) < 1e-6);

  /* Without the queue, a finite clip stops. */
  CHECK_OK(hrt_instance_play(instance, "Hop_Wave", &once));
  CHECK_OK(hrt_instance_queue(instance, "Hop_Idle", NULL));
  CHECK_OK(hrt_instance_clear_queue(instance));
  advance(instance, 1.0, 0, NULL);
  CHECK_OK(hrt_instance_playing(instance, &playing));
  CHECK(playing == 0);
  CHECK_OK(hrt_instance_clip(instance, &clip));
  CHECK(clip == clip_index(project, "Hop_Wave"));
  CHECK_OK(hrt_instance_frame(instance, &frame));
  CHECK(frame > 19 && frame <= 21);

  /* Markers: id 7 at frame 3 of Hop_Idle, once per pass. */
  CHECK_OK(hrt_instance_add_marker(instance, "Hop_Idle", 3, 7));
  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", NULL));
  memset(&log, 0, sizeof log);
  advance(instance, 1.5, 0, &log); /* 36 frames: one full pass and half of the next */
  CHECK(log.count[HRT_EVENT_MARKER] == 2);
  CHECK(fabs(log.first_time[HRT_EVENT_MARKER] - 2.0 / 24) < 1e-6);
  CHECK_OK(hrt_instance_clear_markers(instance));
  memset(&log, 0, sizeof log);
  advance(instance, 1.0, 0, &log);
  CHECK(log.count[HRT_EVENT_MARKER] == 0);

  /* A marker's id comes through. */
  CHECK_OK(hrt_instance_add_marker(instance, "Hop_Idle", 2, 99));
  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", NULL));
  CHECK_OK(hrt_instance_update(instance, 0.1, &events, &count));
  found_sound = 0;
  for (k = 0; k < count; ++k) {
    if (events[k].type == HRT_EVENT_MARKER) found_sound += events[k].marker == 99 && events[k].frame == 2;
  }
  CHECK(found_sound == 1);

  CHECK_OK(hrt_instance_destroy(instance));
  CHECK_OK(hrt_project_release(project));
}

static void test_playback(void) {
  hrt_project* project = open_demo(demo_folder);
  hrt_instance* instance = NULL;
  hrt_project* owner = NULL;
  hrt_play_options options;
  double frame = 0, fps = 0;
  int32_t flag = 0;
  uint32_t clip = 0;
  const hrt_event* events = NULL;
  size_t count = 0;

  REQUIRE(hrt_instance_create(project, &instance) == HRT_OK);
  CHECK_OK(hrt_instance_project(instance, &owner));
  CHECK(owner == project);

  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", NULL));
  CHECK_OK(hrt_instance_playing(instance, &flag));
  CHECK(flag == 1);
  CHECK_OK(hrt_instance_update(instance, 0, &events, &count));
  CHECK_OK(hrt_instance_frame(instance, &frame));
  CHECK(frame == 1);

  /* Seek, pause, speed. */
  CHECK_OK(hrt_instance_seek(instance, 10));
  CHECK_OK(hrt_instance_update(instance, 0, &events, &count));
  CHECK_OK(hrt_instance_frame(instance, &frame));
  CHECK(fabs(frame - 10) < 1e-9);
  CHECK_OK(hrt_instance_set_paused(instance, 1));
  CHECK_OK(hrt_instance_paused(instance, &flag));
  CHECK(flag == 1);
  CHECK_OK(hrt_instance_update(instance, 0.5, &events, &count));
  CHECK_OK(hrt_instance_frame(instance, &frame));
  CHECK(fabs(frame - 10) < 1e-9);
  CHECK_OK(hrt_instance_set_paused(instance, 0));
  CHECK_OK(hrt_instance_paused(instance, &flag));
  CHECK(flag == 0);
  CHECK_OK(hrt_instance_set_speed(instance, 2));
  CHECK_OK(hrt_instance_update(instance, 0.125, &events, &count)); /* 3 frames at 24 fps, ×2 */
  CHECK_OK(hrt_instance_frame(instance, &frame));
  CHECK(fabs(frame - 16) < 1e-9);

  /* Frame rates: the instance's default, then the options'. */
  CHECK_OK(hrt_instance_set_default_frame_rate(instance, 12));
  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", NULL));
  CHECK_OK(hrt_instance_frame_rate(instance, &fps));
  CHECK(fps == 12);
  CHECK_OK(hrt_play_options_default(&options));
  CHECK(options.mode == HRT_PLAY_LOOP && options.speed == 1 && options.passes == 0 && options.frame_rate == 0);
  options.frame_rate = 30;
  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", &options));
  CHECK_OK(hrt_instance_frame_rate(instance, &fps));
  CHECK(fps == 30);

  /* Options: a range, reverse, whole frames, a static frame. */
  CHECK_OK(hrt_play_options_default(&options));
  options.first_frame = 5;
  options.last_frame = 8;
  options.whole_frames = 1;
  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", &options));
  CHECK_OK(hrt_instance_set_default_frame_rate(instance, 24));
  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", &options));
  CHECK_OK(hrt_instance_update(instance, 1.5 / 24, &events, &count));
  CHECK_OK(hrt_instance_frame(instance, &frame));
  CHECK(frame == 6); /* 5 + 1.5 floored */
  CHECK_OK(hrt_instance_update(instance, 3.0 / 24, &events, &count)); /* 4.5 frames into a 4-frame loop */
  CHECK_OK(hrt_instance_frame(instance, &frame));
  CHECK(frame == 5);

  CHECK_OK(hrt_play_options_default(&options));
  options.mode = HRT_PLAY_ONCE;
  options.reverse = 1;
  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", &options));
  CHECK_OK(hrt_instance_update(instance, 0.5 / 24, &events, &count));
  CHECK_OK(hrt_instance_frame(instance, &frame));
  CHECK(frame > 20 && frame <= 25); /* backwards from the end */

  CHECK_OK(hrt_play_options_default(&options));
  options.mode = HRT_PLAY_STATIC;
  options.first_frame = 7;
  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", &options));
  CHECK_OK(hrt_instance_update(instance, 2, &events, &count));
  CHECK_OK(hrt_instance_frame(instance, &frame));
  CHECK(frame == 7);

  /* Ping-pong, two passes: forward then backward, then it ends near frame 1. */
  CHECK_OK(hrt_play_options_default(&options));
  options.mode = HRT_PLAY_PING_PONG;
  options.passes = 2;
  CHECK_OK(hrt_instance_play(instance, "Hop_Walk", &options));
  CHECK_OK(hrt_instance_update(instance, 20.0 / 24, &events, &count)); /* 4 frames into the way back */
  CHECK_OK(hrt_instance_frame(instance, &frame));
  CHECK(frame < 16 && frame > 10);
  CHECK_OK(hrt_instance_update(instance, 1, &events, &count));
  CHECK_OK(hrt_instance_playing(instance, &flag));
  CHECK(flag == 0);

  /* Crossfade Idle → Walk over half a second: Walk shows (the target) and the fade ends. */
  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", NULL));
  CHECK_OK(hrt_instance_update(instance, 0.2, &events, &count));
  CHECK_OK(hrt_instance_crossfade(instance, "Hop_Walk", 0.5, NULL));
  CHECK_OK(hrt_instance_update(instance, 0.1, &events, &count));
  CHECK_OK(hrt_instance_crossfading(instance, &flag));
  CHECK(flag == 1);
  CHECK_OK(hrt_instance_clip(instance, &clip));
  CHECK(clip == clip_index(project, "Hop_Walk"));
  CHECK_OK(hrt_instance_update(instance, 0.5, &events, &count));
  CHECK_OK(hrt_instance_crossfading(instance, &flag));
  CHECK(flag == 0);
  CHECK_OK(hrt_instance_frame(instance, &frame));
  CHECK(fabs(frame - (1 + 0.6 * 24)) < 1e-6);

  CHECK_OK(hrt_instance_destroy(instance));
  CHECK_OK(hrt_project_release(project));
}

/* Checks that draw data is well formed; returns the number of vertices. */
static uint32_t check_draw_data(const hrt_draw_data* d, uint32_t sheets, int* masks) {
  uint32_t b, k, next = 0;
  CHECK(d->vertex_count > 0 && d->index_count > 0 && d->batch_count > 0);
  CHECK(d->positions != NULL && d->colors != NULL && d->uvs != NULL && d->matte_coords != NULL && d->indices != NULL &&
        d->batches != NULL);
  CHECK(d->masked_first <= d->masked_end && d->masked_end <= d->vertex_count);
  CHECK(d->static_version != 0 && d->color_version != 0);
  CHECK(d->index_count % 3 == 0);
  for (k = 0; k < d->index_count; ++k) {
    if (d->indices[k] >= d->vertex_count) {
      CHECK(d->indices[k] < d->vertex_count);
      break;
    }
  }
  for (b = 0; b < d->batch_count; ++b) {
    const hrt_batch* batch = &d->batches[b];
    CHECK(batch->first_index == next); /* consecutive, covering every index */
    next = batch->first_index + batch->index_count;
    CHECK(batch->sheet < sheets);
    CHECK(batch->mask <= HRT_MASK_INVERSE_CUTTER);
    if (batch->mask != HRT_MASK_NONE) {
      CHECK(batch->matte_sheet < sheets);
      CHECK(batch->matte_rect[0] < batch->matte_rect[2] && batch->matte_rect[1] < batch->matte_rect[3]);
    }
    if (masks) masks[batch->mask] = 1;
  }
  CHECK(next == d->index_count);
  for (k = 0; k < d->vertex_count; ++k) {
    const hrt_vertex_color* c = &d->colors[k];
    const hrt_vertex_uv* v = &d->uvs[k];
    const hrt_vertex_position* p = &d->positions[k];
    const hrt_matte_coord* m = &d->matte_coords[k];
    CHECK(c->r <= c->a && c->g <= c->a && c->b <= c->a);
    CHECK(v->u >= -1e-4f && v->u <= 1.0001f && v->v >= -1e-4f && v->v <= 1.0001f);
    CHECK(fabsf(p->x) < 1000 && fabsf(p->y) < 1000);
    if (k < d->masked_first || k >= d->masked_end) CHECK(m->mu == 0 && m->mv == 0);
    if (failures > 20) break;
  }
  return d->vertex_count;
}

/* Textures split into pages for an engine that takes at most 400 pixels a side. */
static void test_pages(void) {
  hrt_project* project = NULL;
  hrt_instance* instance = NULL;
  hrt_open_options options;
  hrt_draw_data draw;
  uint32_t sheets = 0, i, sheets_plain = 0;
  int masks[3] = {0, 0, 0};
  const hrt_event* events = NULL;
  size_t count = 0;

  memset(&options, 0, sizeof options);
  options.max_texture_side = 400;
  REQUIRE(hrt_import_open(demo_folder, &options, &project) == HRT_OK);
  CHECK_OK(hrt_project_sheet_count(project, &sheets));
  for (i = 0; i < sheets; ++i) {
    hrt_sheet_info info;
    int32_t w = 0, h = 0;
    CHECK_OK(hrt_project_sheet_info(project, i, &info));
    CHECK(info.width <= 400 && info.height <= 400);
    CHECK_FAILS(hrt_project_sheet_pixels(project, i, NULL, 0, &w, &h), HRT_ERROR_BUFFER_TOO_SMALL);
    CHECK(w == info.width && h == info.height);
  }
  REQUIRE(hrt_instance_create(project, &instance) == HRT_OK);
  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", NULL));
  CHECK_OK(hrt_instance_update(instance, 0, &events, &count));
  CHECK_OK(hrt_instance_draw_data(instance, &draw));
  CHECK(check_draw_data(&draw, sheets, masks) > 0); /* every batch names one of the pages */
  CHECK(masks[HRT_MASK_CUTTER] && masks[HRT_MASK_INVERSE_CUTTER]);
  CHECK_OK(hrt_instance_destroy(instance));
  CHECK_OK(hrt_project_release(project));

  REQUIRE(hrt_import_open(demo_folder, NULL, &project) == HRT_OK); /* null options: as opened */
  CHECK_OK(hrt_project_sheet_count(project, &sheets_plain));
  CHECK(sheets_plain == 2 && sheets > sheets_plain);
  CHECK_OK(hrt_project_release(project));
  options.max_texture_side = 300; /* the balloon is 340 pixels tall */
  CHECK_FAILS(hrt_import_open(demo_folder, &options, &project), HRT_ERROR_LIMIT);
  CHECK(project == NULL);
}

/* hrt_open_options.clips: an export loaded with the clips a game plays, and hostile lists. */
static void test_clips(void) {
  const char* walk_and_props[] = {"Hop_Walk", "Hop_Props"};
  const char* unknown[] = {"Hop_Walk", "%s%n"};
  const char* with_null[] = {"Hop_Walk", NULL};
  hrt_project* project = NULL;
  hrt_instance* instance = NULL;
  hrt_open_options options;
  uint32_t count = 0, clip = 0;
  const hrt_event* events = NULL;
  size_t event_count = 0;
  const char* paths[2];
  int k;
  paths[0] = demo_folder;
  paths[1] = demo_tbg;

  memset(&options, 0, sizeof options);
  for (k = 0; k < 2; ++k) {
    options.clips = walk_and_props;
    options.clip_count = 2;
    REQUIRE(hrt_import_open(paths[k], &options, &project) == HRT_OK);
    CHECK_OK(hrt_project_clip_count(project, &count));
    CHECK(count == 2);
    CHECK_FAILS(hrt_project_find_clip(project, "Hop_Idle", &clip), HRT_ERROR_NOT_FOUND);
    REQUIRE(hrt_instance_create(project, &instance) == HRT_OK);
    CHECK_OK(hrt_instance_play(instance, "Hop_Walk", NULL));
    CHECK_OK(hrt_instance_update(instance, 0.5, &events, &event_count));
    CHECK_OK(hrt_instance_destroy(instance));
    CHECK_OK(hrt_project_release(project));
  }
  options.clips = unknown;
  CHECK_FAILS(hrt_import_open(demo_folder, &options, &project), HRT_ERROR_NOT_FOUND);
  CHECK(project == NULL && strstr(hrt_last_error(), "no clip named '%s%n'") != NULL);
  CHECK(strstr(hrt_last_error(), "'Hop_Idle', 'Hop_Walk'") != NULL);
  options.clips = with_null;
  CHECK_FAILS(hrt_import_open(demo_folder, &options, &project), HRT_ERROR_INVALID_ARGUMENT);
  options.clips = NULL;
  CHECK_FAILS(hrt_import_open(demo_folder, &options, &project), HRT_ERROR_INVALID_ARGUMENT);
  options.clip_count = 0; /* a null list of no names: every clip */
  REQUIRE(hrt_import_open(demo_folder, &options, &project) == HRT_OK);
  CHECK_OK(hrt_project_clip_count(project, &count));
  CHECK(count == 4);
  CHECK_OK(hrt_project_release(project));
  /* A compiled .hrt opens whole, whatever the list. */
  options.clips = walk_and_props;
  options.clip_count = 1;
  REQUIRE(hrt_import_open(demo_hrt, &options, &project) == HRT_OK);
  CHECK_OK(hrt_project_clip_count(project, &count));
  CHECK(count == 4);
  CHECK_OK(hrt_project_release(project));
}

static void test_draw(void) {
  hrt_project* project = open_demo(demo_folder);
  hrt_instance* instance = NULL;
  hrt_draw_data draw;
  hrt_draw_settings settings;
  hrt_bounds hd_bounds, sd_bounds;
  uint32_t sheets = 0, sd = HRT_NO_INDEX, i, k;
  int masks[3] = {0, 0, 0};
  const hrt_event* events = NULL;
  size_t count = 0;
  uint8_t max_alpha = 0;

  CHECK_OK(hrt_project_sheet_count(project, &sheets));
  for (i = 0; i < sheets; ++i) {
    hrt_sheet_info info;
    CHECK_OK(hrt_project_sheet_info(project, i, &info));
    if (strcmp(info.resolution, "sd") == 0) sd = i;
  }
  REQUIRE(hrt_instance_create(project, &instance) == HRT_OK);
  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", NULL));
  CHECK_OK(hrt_instance_update(instance, 0, &events, &count));
  CHECK_OK(hrt_instance_draw_data(instance, &draw));
  check_draw_data(&draw, sheets, masks);
  /* The mouth is cut by a cutter, the belly pattern by an inverse cutter. */
  CHECK(masks[HRT_MASK_NONE] && masks[HRT_MASK_CUTTER] && masks[HRT_MASK_INVERSE_CUTTER]);
  CHECK_OK(hrt_instance_bounds(instance, &hd_bounds));

  /* The sd resolution: every batch on the sd sheet, the same world box. */
  CHECK_OK(hrt_instance_set_resolution(instance, "sd"));
  CHECK_OK(hrt_instance_update(instance, 0, &events, &count));
  CHECK_OK(hrt_instance_draw_data(instance, &draw));
  check_draw_data(&draw, sheets, NULL);
  for (k = 0; k < draw.batch_count; ++k) CHECK(draw.batches[k].sheet == sd);
  CHECK_OK(hrt_instance_bounds(instance, &sd_bounds));
  CHECK(fabs(sd_bounds.x0 - hd_bounds.x0) < 4 && fabs(sd_bounds.y0 - hd_bounds.y0) < 4 &&
        fabs(sd_bounds.x1 - hd_bounds.x1) < 4 && fabs(sd_bounds.y1 - hd_bounds.y1) < 4);

  /* A half-transparent tint halves every alpha. */
  CHECK_OK(hrt_draw_settings_default(&settings));
  CHECK(settings.mesh_step == 20 && settings.tint[3] == 1);
  settings.tint[3] = 0.5f;
  settings.mesh_step = 8;
  CHECK_OK(hrt_instance_set_draw_settings(instance, &settings));
  CHECK_OK(hrt_instance_update(instance, 0, &events, &count));
  CHECK_OK(hrt_instance_draw_data(instance, &draw));
  check_draw_data(&draw, sheets, NULL);
  for (k = 0; k < draw.vertex_count; ++k) {
    if (draw.colors[k].a > max_alpha) max_alpha = draw.colors[k].a;
  }
  CHECK(max_alpha >= 126 && max_alpha <= 128);

  /* Draw data follows the clip: Walk frame 5 differs from Idle frame 1. */
  CHECK_OK(hrt_instance_play(instance, "Hop_Walk", NULL));
  CHECK_OK(hrt_instance_update(instance, 4.0 / 24, &events, &count));
  CHECK_OK(hrt_instance_bounds(instance, &sd_bounds));
  CHECK(fabs(sd_bounds.y1 - hd_bounds.y1) > 1); /* he is up in the air on his hop */

  /* The static part keeps its version while the draw list stays, and takes a new one with it.
   * Hop_Walk fades its shadow: the colours take a new version every frame, the rest does not. */
  {
    hrt_draw_data again, next;
    uint64_t version, colors;
    int kept = 0, recolored = 0;
    CHECK_OK(hrt_instance_draw_data(instance, &draw));
    CHECK_OK(hrt_instance_draw_data(instance, &again));
    CHECK(again.static_version == draw.static_version && again.color_version == draw.color_version);
    version = draw.static_version;
    colors = draw.color_version;
    for (k = 0; k < 48; ++k) {
      CHECK_OK(hrt_instance_update(instance, 1.0 / 48, &events, &count));
      CHECK_OK(hrt_instance_draw_data(instance, &next));
      check_draw_data(&next, sheets, NULL);
      if (next.static_version == version) ++kept;
      if (next.static_version != version) CHECK(next.color_version != colors); /* new vertices, new colours */
      if (next.color_version != colors) ++recolored;
      version = next.static_version;
      colors = next.color_version;
    }
    CHECK(kept > 40 && recolored > 40);
    CHECK_OK(hrt_instance_set_resolution(instance, "hd")); /* other sprites, other UVs */
    CHECK_OK(hrt_instance_draw_data(instance, &next));
    CHECK(next.static_version != version && next.color_version != colors);
  }

  CHECK_OK(hrt_instance_destroy(instance));
  CHECK_OK(hrt_project_release(project));
}

static void test_props(void) {
  hrt_project* project = open_demo(demo_folder);
  hrt_instance* instance = NULL;
  hrt_draw_data draw;
  uint32_t sheets = 0, alone = 0, with_prop = 0, prop = HRT_NO_INDEX, second = HRT_NO_INDEX, anchors = 0;
  int32_t shown = 0;
  hrt_play_options options;
  hrt_bounds before, after;
  hrt_anchor_info anchor;
  hrt_locator hand;
  const hrt_event* events = NULL;
  size_t count = 0, k;
  int prop_started = 0;

  CHECK_OK(hrt_project_sheet_count(project, &sheets));
  REQUIRE(hrt_instance_create(project, &instance) == HRT_OK);
  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", NULL));
  CHECK_OK(hrt_instance_update(instance, 0, &events, &count));
  CHECK_OK(hrt_instance_anchor_count(instance, &anchors));
  CHECK(anchors == 1);
  CHECK_OK(hrt_instance_anchor(instance, 0, &anchor));
  CHECK(strcmp(anchor.node, "Hop_Hand_R") == 0 && strcmp(anchor.play, "play_Hop") == 0);
  CHECK_OK(hrt_instance_draw_data(instance, &draw));
  alone = check_draw_data(&draw, sheets, NULL);
  CHECK_OK(hrt_instance_bounds(instance, &before));

  CHECK_OK(hrt_instance_attach_prop(instance, "Hop_Props", "Hop_Balloon", anchor.node, NULL, &prop));
  CHECK(prop != HRT_NO_INDEX);
  CHECK_OK(hrt_instance_update(instance, 0, &events, &count));
  CHECK_OK(hrt_instance_prop_shown(instance, prop, &shown));
  CHECK(shown == 1);
  CHECK_OK(hrt_instance_draw_data(instance, &draw));
  with_prop = check_draw_data(&draw, sheets, NULL);
  CHECK(with_prop > alone);
  /* The balloon goes up to about y = +250, above Hop's antenna, next to his right hand (x < 0). */
  CHECK_OK(hrt_instance_bounds(instance, &after));
  CHECK(after.y1 > before.y1 + 10);
  CHECK_OK(hrt_instance_locator(instance, "Hop_Hand_R", &hand));
  CHECK(hand.x < 0);
  /* Above the highest drawing of Hop only the balloon is drawn: what is hit there is the prop's. */
  {
    int hits = 0, x, y;
    for (y = 1; y <= 8; ++y) {
      for (x = 0; x <= 16; ++x) {
        hrt_node_hit hit;
        const double wx = after.x0 + (after.x1 - after.x0) * x / 16;
        const double wy = before.y1 + 0.5 + (after.y1 - before.y1 - 1) * y / 8;
        CHECK_OK(hrt_instance_node_at(instance, wx, wy, &hit));
        if (!hit.node_name) continue;
        ++hits;
        CHECK(hit.prop == prop && strcmp(hit.node_name, "Balloon") == 0);
      }
    }
    CHECK(hits > 0);
  }

  /* The prop's own time: its ClipStarted event carries its prop id. */
  CHECK_OK(hrt_play_options_default(&options));
  CHECK_OK(hrt_instance_play_prop(instance, prop, &options));
  CHECK_OK(hrt_instance_update(instance, 0.1, &events, &count));
  for (k = 0; k < count; ++k) {
    if (events[k].prop == prop) {
      prop_started += events[k].type == HRT_EVENT_CLIP_STARTED;
      CHECK(strcmp(events[k].clip_name, "Hop_Props") == 0);
    }
  }
  CHECK(prop_started == 1);

  /* It follows the anchor into another clip that has one. */
  CHECK_OK(hrt_instance_play(instance, "Hop_Walk", NULL));
  CHECK_OK(hrt_instance_update(instance, 0.1, &events, &count));
  CHECK_OK(hrt_instance_prop_shown(instance, prop, &shown));
  CHECK(shown == 1);

  /* Detached: gone from the draw data; its id is no longer valid. */
  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", NULL));
  CHECK_OK(hrt_instance_detach_prop(instance, prop));
  CHECK_OK(hrt_instance_update(instance, 0, &events, &count));
  CHECK_OK(hrt_instance_prop_shown(instance, prop, &shown));
  CHECK(shown == 0);
  CHECK_OK(hrt_instance_draw_data(instance, &draw));
  CHECK(draw.vertex_count == alone);
  CHECK_STATUS(hrt_instance_detach_prop(instance, prop), HRT_ERROR_NOT_FOUND);
  CHECK_STATUS(hrt_instance_play_prop(instance, prop, NULL), HRT_ERROR_NOT_FOUND);

  /* Attached again, with the play named: a new id. */
  CHECK_OK(hrt_instance_attach_prop(instance, "Hop_Props", "Hop_Balloon", "Hop_Hand_R", "play_Hop", &second));
  CHECK(second != HRT_NO_INDEX && second != prop);
  CHECK_STATUS(hrt_instance_attach_prop(instance, "Hop_Props", "Hop_Balloon", "Hop_Foot", NULL, &prop),
               HRT_ERROR_NOT_FOUND);

  CHECK_OK(hrt_instance_destroy(instance));
  CHECK_OK(hrt_project_release(project));
}

static void test_queries(void) {
  hrt_project* project = open_demo(demo_folder);
  hrt_instance* instance = NULL;
  hrt_bounds bounds, clip_bounds;
  hrt_locator hand;
  const hrt_point* hull = NULL;
  const hrt_point* ring = NULL;
  size_t hull_count = 0, ring_count = 0, k;
  uint32_t polygons = 0, p;
  hrt_node_hit hit;
  const char* value = NULL;
  double area = 0;
  const hrt_event* events = NULL;
  size_t count = 0;
  const hrt_joint* joints = NULL;
  const hrt_bone* bones = NULL;
  size_t joint_count = 0, bone_count = 0, roots = 0, mattes = 0, mouth = HRT_NO_INDEX;

  REQUIRE(hrt_instance_create(project, &instance) == HRT_OK);
  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", NULL));
  CHECK_OK(hrt_instance_update(instance, 0, &events, &count));

  /* Frame bounds inside the whole clip's, and about Hop's size. */
  CHECK_OK(hrt_instance_bounds(instance, &bounds));
  CHECK_OK(hrt_project_clip_bounds(project, clip_index(project, "Hop_Idle"), NULL, &clip_bounds));
  CHECK(!bounds.empty);
  CHECK(bounds.x0 >= clip_bounds.x0 - 1e-6 && bounds.x1 <= clip_bounds.x1 + 1e-6);
  CHECK(bounds.y0 >= clip_bounds.y0 - 1e-6 && bounds.y1 <= clip_bounds.y1 + 1e-6);
  CHECK(bounds.y0 < -180 && bounds.y1 > 200 && bounds.x1 - bounds.x0 > 200);

  /* Convex hull: counter-clockwise (positive area), inside the bounds. */
  CHECK_OK(hrt_instance_convex_hull(instance, &hull, &hull_count));
  CHECK(hull_count >= 3 && hull != NULL);
  for (k = 0; k < hull_count; ++k) {
    const hrt_point a = hull[k], b = hull[(k + 1) % hull_count];
    area += a.x * b.y - b.x * a.y;
    CHECK(a.x >= bounds.x0 - 1e-6 && a.x <= bounds.x1 + 1e-6 && a.y >= bounds.y0 - 1e-6 && a.y <= bounds.y1 + 1e-6);
  }
  CHECK(area / 2 > 0.3 * (bounds.x1 - bounds.x0) * (bounds.y1 - bounds.y0));

  /* Outline polygons: at least one ring, each at least a triangle, inside the bounds. */
  CHECK_OK(hrt_instance_outline_polygons(instance, &polygons));
  CHECK(polygons >= 1);
  for (p = 0; p < polygons; ++p) {
    CHECK_OK(hrt_instance_outline_polygon(instance, p, &ring, &ring_count));
    CHECK(ring_count >= 3);
    for (k = 0; k < ring_count; ++k) {
      CHECK(ring[k].x >= bounds.x0 - 1 && ring[k].x <= bounds.x1 + 1 && ring[k].y >= bounds.y0 - 1 &&
            ring[k].y <= bounds.y1 + 1);
    }
  }

  /* Skeleton: one joint per pose node, parents in range, the mouth where node_at found it; the
   * demo's three bones, the antenna's at rest from (0, 150) to (0, 168) on frame 1. */
  CHECK_OK(hrt_instance_skeleton(instance, &joints, &joint_count));
  CHECK(joint_count > 10 && joints != NULL);
  for (k = 0; k < joint_count; ++k) {
    CHECK(joints[k].name != NULL && isfinite(joints[k].x) && isfinite(joints[k].y));
    CHECK(joints[k].parent == HRT_NO_INDEX || (joints[k].parent < joint_count && joints[k].parent != k));
    roots += joints[k].parent == HRT_NO_INDEX;
    mattes += joints[k].in_matte;
    if (strcmp(joints[k].name, "Hop_Mouth") == 0) mouth = k;
  }
  CHECK(roots >= 1 && roots < joint_count && mattes >= 1);
  CHECK_OK(hrt_instance_node_at(instance, 0, 58, &hit));
  REQUIRE(mouth == hit.pose_index);
  CHECK_OK(hrt_instance_bones(instance, &bones, &bone_count));
  REQUIRE(bone_count == 3 && bones != NULL);
  for (k = 0; k < bone_count; ++k) {
    CHECK(bones[k].joint < joint_count);
    CHECK(bones[k].parent == HRT_NO_INDEX || bones[k].parent < bone_count);
  }
  CHECK(strcmp(joints[bones[0].joint].name, "Hop_Antenna_Bone") == 0 && bones[0].parent == HRT_NO_INDEX);
  CHECK(bones[1].parent == 0 && bones[2].parent == 1); /* one chain: each bone starts where its parent ends */
  CHECK(bones[1].start.x == bones[0].end.x && bones[1].start.y == bones[0].end.y);
  CHECK(fabs(bones[0].rest_start.x) < 1e-6 && fabs(bones[0].rest_start.y - 150) < 1e-6);
  CHECK(fabs(bones[0].rest_end.x) < 1e-5 && fabs(bones[0].rest_end.y - 168) < 1e-6);
  CHECK_OK(hrt_instance_locator(instance, "Hop_Mouth", &hand));
  CHECK(joints[mouth].x == hand.x && joints[mouth].y == hand.y);
  for (k = 0; k < bone_count; ++k) CHECK(joints[bones[k].joint].in_matte == 1); /* inside the deformation */

  /* Which drawing is in front: the mouth at (0, 58) in Idle frame 1, nothing far away. */
  CHECK_OK(hrt_instance_node_at(instance, 0, 58, &hit));
  CHECK(hit.node_name != NULL && strcmp(hit.node_name, "Hop_Mouth") == 0);
  CHECK(hit.pose_index != HRT_NO_INDEX && hit.node != HRT_NO_INDEX && hit.prop == HRT_NO_INDEX);
  CHECK_OK(hrt_instance_node_at(instance, 5000, 5000, &hit));
  CHECK(hit.node_name == NULL && hit.pose_index == HRT_NO_INDEX && hit.node == HRT_NO_INDEX);

  /* Locators and metadata of the current clip. */
  CHECK_OK(hrt_instance_locator(instance, "Hop_Hand_R", &hand));
  CHECK(hand.x < 0 && hand.x > -200 && hand.y > -200 && hand.y < 200);
  CHECK(hand.scale_x > 0.5 && hand.scale_x < 2);
  CHECK_OK(hrt_instance_meta_value(instance, "loop", NULL, &value));
  CHECK(strcmp(value, "true") == 0);
  CHECK_OK(hrt_instance_meta_value(instance, "hitbox", "Hop_Body", &value));
  CHECK(strcmp(value, "-120,-200,120,220") == 0);
  CHECK_OK(hrt_instance_meta_value(instance, "nothing", NULL, &value));
  CHECK(strcmp(value, "") == 0);
  CHECK_OK(hrt_instance_play(instance, "Hop_Wave", NULL));
  CHECK_OK(hrt_instance_meta_value(instance, "loop", NULL, &value));
  CHECK(strcmp(value, "false") == 0);

  CHECK_OK(hrt_instance_destroy(instance));
  CHECK_OK(hrt_project_release(project));
}

static void test_skins(void) {
  /* The demo has no skin groups: setting one is an error; an empty skin of an unknown group too. */
  hrt_project* project = open_demo(demo_folder);
  hrt_instance* instance = NULL;
  hrt_clip_info info;
  const char* s = NULL;
  REQUIRE(hrt_instance_create(project, &instance) == HRT_OK);
  CHECK_OK(hrt_instance_play(instance, "Hop_Idle", NULL));
  CHECK_OK(hrt_project_clip_info(project, 0, &info));
  CHECK(info.skin_group_count == 0);
  CHECK_STATUS(hrt_project_skin_group(project, 0, 0, &s), HRT_ERROR_NOT_FOUND);
  CHECK_STATUS(hrt_instance_set_skin(instance, "Hop_Colours", "Blue"), HRT_ERROR_NOT_FOUND);
  CHECK(strstr(hrt_last_error(), "Hop_Colours") != NULL);
  CHECK_OK(hrt_instance_destroy(instance));
  CHECK_OK(hrt_project_release(project));
}

static void test_instances(void) {
  /* Eight instances of one project, which the caller releases first: they keep it alive, and the
   * same steps give the same draw data in each. */
  enum { N = 8 };
  hrt_project* project = open_demo(demo_folder);
  hrt_instance* instances[N];
  hrt_draw_data first, draw;
  int i, step;
  const hrt_event* events = NULL;
  size_t count = 0;
  for (i = 0; i < N; ++i) {
    REQUIRE(hrt_instance_create(project, &instances[i]) == HRT_OK);
    CHECK_OK(hrt_instance_play(instances[i], i % 2 ? "Hop_Walk" : "Hop_Idle", NULL));
  }
  CHECK_OK(hrt_project_release(project));
  for (step = 0; step < 30; ++step) {
    for (i = 0; i < N; ++i) CHECK_OK(hrt_instance_update(instances[i], 1.0 / 60, &events, &count));
  }
  for (i = 2; i < N; ++i) {
    CHECK_OK(hrt_instance_draw_data(instances[i], &draw));
    CHECK_OK(hrt_instance_draw_data(instances[i % 2], &first)); /* the first one playing that clip */
    CHECK(draw.positions != first.positions);                   /* each instance has its own buffers */
    CHECK(draw.vertex_count == first.vertex_count && draw.index_count == first.index_count);
    if (draw.vertex_count == first.vertex_count && draw.vertex_count > 0) {
      CHECK(memcmp(draw.positions, first.positions, draw.vertex_count * sizeof *draw.positions) == 0);
      CHECK(memcmp(draw.colors, first.colors, draw.vertex_count * sizeof *draw.colors) == 0);
      CHECK(memcmp(draw.uvs, first.uvs, draw.vertex_count * sizeof *draw.uvs) == 0);
    }
  }
  for (i = 0; i < N; ++i) CHECK_OK(hrt_instance_destroy(instances[i])); /* the last frees the project */
}

static void test_prepare(void) {
  /* Preparing a clip builds what playing it needs ahead of time; it plays the same afterwards. */
  hrt_project* project = open_demo(demo_folder);
  hrt_instance *prepared = NULL, *plain = NULL;
  hrt_draw_data a, b;
  int32_t playing = 1;
  int step;
  const hrt_event* events = NULL;
  size_t count = 0;
  REQUIRE(hrt_instance_create(project, &prepared) == HRT_OK);
  REQUIRE(hrt_instance_create(project, &plain) == HRT_OK);
  CHECK_OK(hrt_instance_prepare(prepared, "Hop_Walk"));
  CHECK_OK(hrt_instance_playing(prepared, &playing));
  CHECK(playing == 0); /* preparing plays nothing */
  CHECK_FAILS(hrt_instance_draw_data(prepared, &a), HRT_ERROR_STATE);
  CHECK_OK(hrt_instance_prepare(prepared, "Hop_Walk")); /* again: nothing more to do */
  CHECK_OK(hrt_instance_play(prepared, "Hop_Walk", NULL));
  CHECK_OK(hrt_instance_play(plain, "Hop_Walk", NULL));
  for (step = 0; step < 10; ++step) {
    CHECK_OK(hrt_instance_update(prepared, 1.0 / 60, &events, &count));
    CHECK_OK(hrt_instance_update(plain, 1.0 / 60, &events, &count));
  }
  CHECK_OK(hrt_instance_draw_data(prepared, &a));
  CHECK_OK(hrt_instance_draw_data(plain, &b));
  CHECK(a.vertex_count == b.vertex_count && a.index_count == b.index_count && a.vertex_count > 0);
  if (a.vertex_count == b.vertex_count && a.vertex_count > 0) {
    CHECK(memcmp(a.positions, b.positions, a.vertex_count * sizeof *a.positions) == 0);
    CHECK(memcmp(a.colors, b.colors, a.vertex_count * sizeof *a.colors) == 0);
    CHECK(memcmp(a.uvs, b.uvs, a.vertex_count * sizeof *a.uvs) == 0);
    CHECK(memcmp(a.matte_coords, b.matte_coords, a.vertex_count * sizeof *a.matte_coords) == 0);
  }
  /* Its errors: the status of each code. */
  CHECK_FAILS(hrt_instance_prepare(NULL, "Hop_Walk"), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_prepare(prepared, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_instance_prepare(prepared, "Hop_Dance"), HRT_ERROR_NOT_FOUND);
  CHECK(strstr(hrt_last_error(), "Hop_Dance") != NULL);
  CHECK_FAILS(hrt_instance_prepare(prepared, "Hop_Props"), HRT_ERROR_INVALID_ARGUMENT); /* a props clip */
  CHECK(strstr(hrt_last_error(), "props clip") != NULL && strstr(hrt_last_error(), "<input>") == NULL);
  CHECK_OK(hrt_instance_destroy(prepared));
  CHECK_OK(hrt_instance_destroy(plain));
  CHECK_OK(hrt_project_release(project));
}

/* ---- opening from memory and through a reader ---------------------------------------------- */

typedef struct {
  unsigned char* bytes;
  size_t size;
} file_bytes;

static file_bytes read_whole(const char* path) {
  file_bytes f = {NULL, 0};
  FILE* in = fopen(path, "rb");
  long n;
  REQUIRE(in != NULL);
  REQUIRE(fseek(in, 0, SEEK_END) == 0 && (n = ftell(in)) > 0 && fseek(in, 0, SEEK_SET) == 0);
  f.size = (size_t)n;
  f.bytes = (unsigned char*)malloc(f.size);
  REQUIRE(f.bytes != NULL && fread(f.bytes, 1, f.size, in) == f.size);
  fclose(in);
  return f;
}

/* A reader over bytes that checks what hrt asks of it. `fail_at`: the read covering that offset
 * fails (or -1). `true_size`: how many bytes there really are (a reader whose size lies). */
typedef struct {
  const unsigned char* bytes;
  uint64_t true_size;
  int64_t fail_at;
  int reads, bad_requests;
  uint64_t largest;
} test_source;

static hrt_status test_read(void* user, uint64_t offset, void* buffer, size_t length) {
  test_source* src = (test_source*)user;
  ++src->reads;
  if (length > src->largest) src->largest = length;
  if (length > (1u << 20)) ++src->bad_requests; /* pieces of at most 1 MiB, as documented */
  if (src->fail_at >= 0 && (uint64_t)src->fail_at >= offset && (uint64_t)src->fail_at < offset + length) {
    return HRT_ERROR_INTERNAL;
  }
  if (offset > src->true_size || length > src->true_size - offset) return HRT_ERROR_INVALID_ARGUMENT;
  memcpy(buffer, src->bytes + offset, length);
  return HRT_OK;
}

static hrt_reader reader_of(test_source* src, uint64_t size) {
  hrt_reader r;
  r.user = src;
  r.size = size;
  r.read = test_read;
  return r;
}

static uint32_t clip_count_of(hrt_project* project) {
  uint32_t n = 0;
  CHECK_OK(hrt_project_clip_count(project, &n));
  return n;
}

static void test_memory(void) {
  file_bytes hrt = read_whole(demo_hrt), tbg = read_whole(demo_tbg);
  hrt_project* project = NULL;
  hrt_project* reference = open_demo(demo_hrt);
  const uint32_t clips = clip_count_of(reference);
  uint32_t sheets = 0, i;

  /* The runtime: a .hrt from memory is the same project; a .tbg is the importer's. */
  CHECK_OK(hrt_project_open_memory(hrt.bytes, hrt.size, "demo.hrt", NULL, &project));
  REQUIRE(project != NULL);
  CHECK(clip_count_of(project) == clips);
  CHECK_OK(hrt_project_release(project));
  CHECK_FAILS(hrt_project_open_memory(tbg.bytes, tbg.size, "demo.tbg", NULL, &project), HRT_ERROR_UNSUPPORTED);
  CHECK(project == NULL && strstr(hrt_last_error(), "demo.tbg") != NULL && strstr(hrt_last_error(), "hrt_import_open") != NULL);

  /* The importer: a .tbg from memory, told by content whatever its name; its sheets are kept in the
   * project, so their pixels come without a file. */
  CHECK_OK(hrt_import_open_memory(tbg.bytes, tbg.size, "renamed.bin", NULL, &project));
  REQUIRE(project != NULL);
  CHECK(clip_count_of(project) == clips);
  CHECK_OK(hrt_project_sheet_count(project, &sheets));
  CHECK(sheets == 2);
  for (i = 0; i < sheets; ++i) {
    hrt_sheet_info info;
    int32_t w = 0, h = 0;
    uint8_t* rgba;
    CHECK_OK(hrt_project_sheet_info(project, i, &info));
    CHECK(info.png != NULL && info.png_size > 8 && info.file_path == NULL);
    CHECK_FAILS(hrt_project_sheet_pixels(project, i, NULL, 0, &w, &h), HRT_ERROR_BUFFER_TOO_SMALL);
    CHECK(w == info.width && h == info.height && w > 0);
    rgba = (uint8_t*)malloc((size_t)w * (size_t)h * 4);
    CHECK_OK(hrt_project_sheet_pixels(project, i, rgba, (size_t)w * (size_t)h * 4, &w, &h));
    free(rgba);
  }
  { /* no export to read the sound from: an error that says so */
    size_t size = 0;
    CHECK_FAILS(hrt_project_read_file(project, "audio/hop.wav", NULL, 0, &size), HRT_ERROR_UNSUPPORTED);
  }
  CHECK_OK(hrt_project_release(project));
  CHECK_OK(hrt_import_open_memory(hrt.bytes, hrt.size, NULL, NULL, &project));
  CHECK(clip_count_of(project) == clips);
  CHECK_OK(hrt_project_release(project));

  /* Hostile values, both parts alike. */
  CHECK_FAILS(hrt_project_open_memory(NULL, 16, "x", NULL, &project), HRT_ERROR_INVALID_ARGUMENT);
  CHECK(project == NULL);
  CHECK_FAILS(hrt_import_open_memory(NULL, 16, "x", NULL, &project), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_open_memory(hrt.bytes, hrt.size, "x", NULL, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_import_open_memory(hrt.bytes, hrt.size, "x", NULL, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_project_open_memory(NULL, 0, "empty.hrt", NULL, &project), HRT_ERROR_CORRUPT);
  CHECK(strstr(hrt_last_error(), "empty.hrt") != NULL);
  CHECK_FAILS(hrt_import_open_memory(hrt.bytes, 0, "empty.tbg", NULL, &project), HRT_ERROR_UNSUPPORTED);
  CHECK(strstr(hrt_last_error(), "empty.tbg") != NULL);
  /* Truncated: a load error naming the input and a byte offset. */
  CHECK_FAILS(hrt_project_open_memory(hrt.bytes, hrt.size / 2, "half.hrt", NULL, &project), HRT_ERROR_CORRUPT);
  CHECK(strstr(hrt_last_error(), "half.hrt at byte") != NULL);
  CHECK_FAILS(hrt_import_open_memory(tbg.bytes, tbg.size / 2, "half.tbg", NULL, &project), HRT_ERROR_CORRUPT);
  CHECK(strstr(hrt_last_error(), "half.tbg") != NULL);
  CHECK_FAILS(hrt_import_open_memory(hrt.bytes + 8, 64, "junk", NULL, &project), HRT_ERROR_UNSUPPORTED);
  CHECK(strstr(hrt_last_error(), "junk") != NULL);
  CHECK(project == NULL);
  CHECK_OK(hrt_project_release(reference));
  free(hrt.bytes);
  free(tbg.bytes);
}

static void test_reader(void) {
  file_bytes hrt = read_whole(demo_hrt), tbg = read_whole(demo_tbg);
  hrt_project* project = NULL;
  test_source src;
  hrt_reader reader;
  uint32_t clips;

  memset(&src, 0, sizeof src);
  src.bytes = hrt.bytes;
  src.true_size = hrt.size;
  src.fail_at = -1;
  reader = reader_of(&src, hrt.size);
  CHECK_OK(hrt_project_open_reader(&reader, "demo.hrt", NULL, &project));
  REQUIRE(project != NULL);
  clips = clip_count_of(project);
  CHECK(clips > 0 && src.reads > 0 && src.bad_requests == 0);
  CHECK_OK(hrt_project_release(project));

  memset(&src, 0, sizeof src);
  src.bytes = tbg.bytes;
  src.true_size = tbg.size;
  src.fail_at = -1;
  reader = reader_of(&src, tbg.size);
  CHECK_FAILS(hrt_project_open_reader(&reader, "demo.tbg", NULL, &project), HRT_ERROR_UNSUPPORTED);
  CHECK_OK(hrt_import_open_reader(&reader, "demo.tbg", NULL, &project));
  REQUIRE(project != NULL);
  CHECK(clip_count_of(project) == clips && src.bad_requests == 0);
  CHECK_OK(hrt_project_release(project));

  /* A read that fails: a load error naming the input, where, and the reader's status. */
  src.bytes = hrt.bytes;
  src.true_size = hrt.size;
  src.fail_at = (int64_t)(hrt.size / 2);
  reader = reader_of(&src, hrt.size);
  CHECK_FAILS(hrt_project_open_reader(&reader, "failing.hrt", NULL, &project), HRT_ERROR_IO);
  CHECK(project == NULL && strstr(hrt_last_error(), "failing.hrt") != NULL &&
        strstr(hrt_last_error(), "HRT_ERROR_INTERNAL") != NULL);
  src.fail_at = 0;
  CHECK_FAILS(hrt_import_open_reader(&reader, "failing.tbg", NULL, &project), HRT_ERROR_IO);
  CHECK(strstr(hrt_last_error(), "failing.tbg") != NULL);

  /* A size that lies: larger than the bytes (the reader refuses past its end), smaller (truncated),
   * and far beyond every limit (refused before anything is read or allocated). */
  src.fail_at = -1;
  reader = reader_of(&src, hrt.size + 100);
  CHECK_FAILS(hrt_project_open_reader(&reader, "longer.hrt", NULL, &project), HRT_ERROR_IO);
  CHECK(strstr(hrt_last_error(), "longer.hrt") != NULL);
  reader = reader_of(&src, hrt.size - 1);
  CHECK_FAILS(hrt_project_open_reader(&reader, "shorter.hrt", NULL, &project), HRT_ERROR_CORRUPT);
  CHECK(strstr(hrt_last_error(), "shorter.hrt") != NULL);
  src.reads = 0;
  reader = reader_of(&src, UINT64_MAX);
  CHECK_FAILS(hrt_project_open_reader(&reader, "huge.hrt", NULL, &project), HRT_ERROR_LIMIT);
  CHECK(strstr(hrt_last_error(), "exceeds the limit") != NULL);
  src.bytes = tbg.bytes;
  src.true_size = tbg.size;
  CHECK_FAILS(hrt_import_open_reader(&reader, "huge.tbg", NULL, &project), HRT_ERROR_LIMIT);
  CHECK(strstr(hrt_last_error(), "exceeds the limit") != NULL);
  CHECK(src.reads <= 4); /* the first bytes only, to tell what it is */
  reader = reader_of(&src, 0);
  CHECK_FAILS(hrt_project_open_reader(&reader, "none.hrt", NULL, &project), HRT_ERROR_CORRUPT);
  CHECK_FAILS(hrt_import_open_reader(&reader, "none.tbg", NULL, &project), HRT_ERROR_UNSUPPORTED);

  /* Null arguments. */
  CHECK_FAILS(hrt_project_open_reader(NULL, "x", NULL, &project), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_import_open_reader(NULL, "x", NULL, &project), HRT_ERROR_INVALID_ARGUMENT);
  reader.read = NULL;
  CHECK_FAILS(hrt_project_open_reader(&reader, "x", NULL, &project), HRT_ERROR_INVALID_ARGUMENT);
  CHECK_FAILS(hrt_import_open_reader(&reader, "x", NULL, &project), HRT_ERROR_INVALID_ARGUMENT);
  reader = reader_of(&src, tbg.size);
  CHECK_FAILS(hrt_import_open_reader(&reader, "x", NULL, NULL), HRT_ERROR_INVALID_ARGUMENT);
  CHECK(project == NULL);
  free(hrt.bytes);
  free(tbg.bytes);
}

int main(int argc, char** argv) {
  const char* which;
  if (argc != 5) {
    fprintf(stderr, "usage: capi_test CASE DEMO_FOLDER DEMO_TBG DEMO_HRT\n");
    return 2;
  }
  which = argv[1];
  demo_folder = argv[2];
  demo_tbg = argv[3];
  demo_hrt = argv[4];
  if (strcmp(which, "errors") == 0) {
    test_errors();
  } else if (strcmp(which, "project_folder") == 0) {
    test_project(demo_folder);
  } else if (strcmp(which, "project_tbg") == 0) {
    test_project(demo_tbg);
  } else if (strcmp(which, "project_hrt") == 0) {
    test_project(demo_hrt);
  } else if (strcmp(which, "events") == 0) {
    test_events();
  } else if (strcmp(which, "playback") == 0) {
    test_playback();
  } else if (strcmp(which, "draw") == 0) {
    test_draw();
  } else if (strcmp(which, "pages") == 0) {
    test_pages();
  } else if (strcmp(which, "clips") == 0) {
    test_clips();
  } else if (strcmp(which, "props") == 0) {
    test_props();
  } else if (strcmp(which, "queries") == 0) {
    test_queries();
  } else if (strcmp(which, "skins") == 0) {
    test_skins();
  } else if (strcmp(which, "instances") == 0) {
    test_instances();
  } else if (strcmp(which, "prepare") == 0) {
    test_prepare();
  } else if (strcmp(which, "memory") == 0) {
    test_memory();
  } else if (strcmp(which, "reader") == 0) {
    test_reader();
  } else {
    fprintf(stderr, "capi_test: unknown case '%s'\n", which);
    return 2;
  }
  if (failures) {
    fprintf(stderr, "capi_test %s: %d check(s) failed\n", which, failures);
    return 1;
  }
  printf("capi_test %s: ok\n", which);
  return 0;
}
