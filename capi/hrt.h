/* hrt.h — the C API of hrt, a runtime for Toon Boom Harmony game exports (docs/c-api.md).
 *
 * C99. Two opaque handles: an hrt_project (a loaded export, immutable, refcounted, safe to read
 * from many threads) and an hrt_instance (one playing character: its time, pose and render
 * buffers; use each instance from one thread at a time). Every function returns an hrt_status:
 * HRT_OK (0) or an error code, with a message from hrt_last_error() on the calling thread. Null or
 * out-of-range arguments are errors, never crashes; no C++ exception leaves the library.
 *
 * Strings returned by the library are NUL-terminated UTF-8 owned by the project; they stay valid
 * as long as the project lives. Pointers into an instance's buffers (events, draw data, hull,
 * polygons) stay valid until the next call that changes that instance. */
#ifndef HRT_H
#define HRT_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* HRT_API: what the shared libraries export. The same definition as <hrt/export.hpp>'s, repeated
 * so that hrt.h stands alone (FFI generators and engine plugins copy it by itself). */
#ifndef HRT_API
#if defined(_WIN32)
#define HRT_API
#else
#define HRT_API __attribute__((visibility("default")))
#endif
#endif

#define HRT_VERSION_MAJOR 0
#define HRT_VERSION_MINOR 1
#define HRT_VERSION_PATCH 0

/* ---- status and errors -------------------------------------------------------------------- */

/* Each hrt::ErrorCode of the C++ API has one status (docs/c-api.md); BUFFER_TOO_SMALL is the C
 * API's own. HRT_ERROR_LOAD is kept for the ABI and no longer returned: a failed open or load
 * says why with NOT_FOUND, IO, PARSE, INCONSISTENT, CORRUPT, UNSUPPORTED, LIMIT or OUT_OF_MEMORY. */
typedef int32_t hrt_status;
enum {
  HRT_OK = 0,
  HRT_ERROR_INVALID_ARGUMENT = 1, /* a null handle or pointer, a bad value (NaN, out of range) */
  HRT_ERROR_LOAD = 2,             /* no longer returned (it was: any failed open or load) */
  HRT_ERROR_NOT_FOUND = 3,        /* no clip, node, prop, group, skin, file … of that name or index */
  HRT_ERROR_STATE = 4,            /* not possible now (e.g. nothing is playing) */
  HRT_ERROR_BUFFER_TOO_SMALL = 5, /* a caller-provided buffer is too small */
  HRT_ERROR_OUT_OF_MEMORY = 6,
  HRT_ERROR_INTERNAL = 7,         /* an unexpected failure inside the library */
  HRT_ERROR_UNSUPPORTED = 8,      /* not what this library opens (an export given to the runtime,
                                     a newer .hrt version, not a PNG or ZIP) */
  HRT_ERROR_IO = 9,               /* a file or the caller's reader cannot be opened, read or written */
  HRT_ERROR_PARSE = 10,           /* malformed XML, a missing attribute, a value that is no number */
  HRT_ERROR_INCONSISTENT = 11,    /* the export's files do not fit together (a reference to nothing) */
  HRT_ERROR_CORRUPT = 12,         /* a damaged or truncated .hrt, PNG or ZIP */
  HRT_ERROR_LIMIT = 13            /* a load limit exceeded (file size, nodes, texture side …) */
};

/* The message of the last failing call on this thread ("" when none failed yet). Successful
 * calls leave it as it is. Valid until the next failing call on this thread. */
HRT_API const char* hrt_last_error(void);
/* Empties this thread's message (so that a later failure is told apart from an earlier one). */
HRT_API hrt_status hrt_clear_error(void);
/* A short name of a status code ("HRT_ERROR_NOT_FOUND"); never null. */
HRT_API const char* hrt_status_name(hrt_status status);
/* The library's version as major·10000 + minor·100 + patch. */
HRT_API hrt_status hrt_version(uint32_t* out_version);

/* Index value meaning "none" (e.g. an event that belongs to no prop). */
#define HRT_NO_INDEX 0xFFFFFFFFu

/* ---- projects ------------------------------------------------------------------------------ */

typedef struct hrt_project hrt_project;

/* Opens a compiled .hrt file (`hrt convert` makes them). This is the runtime (libhrt_runtime): an
 * export (a folder or a .tbg archive) gives HRT_ERROR_UNSUPPORTED, with a message saying to open
 * it with hrt_import_open (<hrt/hrt_import.h>, libhrt_import) or to convert it. A damaged .hrt
 * gives HRT_ERROR_CORRUPT naming the byte offset (HRT_ERROR_IO: it cannot be read;
 * HRT_ERROR_NOT_FOUND: no such file). The new project has one reference;
 * hrt_project_release drops it. Instances hold their own. */
HRT_API hrt_status hrt_project_open(const char* path, hrt_project** out_project);

/* Options of the hrt_project_open* and hrt_import_open* calls; zero-initialise, then set what you
 * need. A null options pointer means all zero. */
typedef struct {
  /* The largest texture side the engine takes (0: any). Sheets wider or taller are repacked into
   * pages of at most that side (exports, by the importer): each page is a sheet of its own
   * (hrt_project_sheet_count counts them, hrt_project_sheet_pixels gives their pixels) and
   * hrt_batch.sheet names the page. A compiled .hrt keeps the pages it was converted with; one
   * whose textures exceed this side fails with HRT_ERROR_LIMIT. */
  uint32_t max_texture_side;
  /* The clips to load from an export (the hrt_import_open* calls), by name: `clip_count`
   * NUL-terminated stage or props clip names at `clips`; 0 loads every clip. Only what those
   * clips play is read and compiled (a game playing one clip of many skips most of the export).
   * A name the export has no clip of fails with HRT_ERROR_NOT_FOUND, naming the clips it has; a
   * null `clips` with a count, or a null name, with HRT_ERROR_INVALID_ARGUMENT. A compiled .hrt
   * always opens whole (`hrt convert --clip` makes one with fewer clips). */
  const char* const* clips;
  size_t clip_count;
} hrt_open_options;
/* hrt_project_open with options. */
HRT_API hrt_status hrt_project_open_with(const char* path, const hrt_open_options* options,
                                         hrt_project** out_project);

/* Bytes the caller supplies (a pak file, an engine's file API): `read` fills `buffer` with
 * `length` bytes at `offset` (offset + length <= size) and returns HRT_OK, or an error status,
 * which fails the open with HRT_ERROR_IO. hrt reads in pieces of at most 1 MiB, only during the
 * open call, never beyond `size` and never more than the load limits allow. */
typedef struct {
  void* user;
  uint64_t size; /* total bytes */
  hrt_status (*read)(void* user, uint64_t offset, void* buffer, size_t length);
} hrt_reader;

/* A compiled .hrt from bytes in memory, which are copied (free them when the call returns).
 * `name` (may be null) names the input in messages. A project opened from memory or a reader
 * has no file beside it: its textures must be embedded (`hrt convert --embed-textures`). */
HRT_API hrt_status hrt_project_open_memory(const void* data, size_t size, const char* name,
                                           const hrt_open_options* options, hrt_project** out_project);
/* A compiled .hrt through a reader. */
HRT_API hrt_status hrt_project_open_reader(const hrt_reader* reader, const char* name,
                                           const hrt_open_options* options, hrt_project** out_project);
HRT_API hrt_status hrt_project_retain(hrt_project* project);
HRT_API hrt_status hrt_project_release(hrt_project* project);

/* Warnings the load produced ("file:line: warning: message"). */
HRT_API hrt_status hrt_project_warning_count(const hrt_project* project, uint32_t* out_count);
HRT_API hrt_status hrt_project_warning(const hrt_project* project, uint32_t index, const char** out_message);

typedef enum { HRT_CLIP_STAGE = 0, HRT_CLIP_PROPS = 1 } hrt_clip_kind;

typedef struct {
  const char* name;
  int32_t kind;          /* hrt_clip_kind */
  float length;          /* in frames (frames 1 … length) */
  float frame_rate;      /* the export's play@framerate, 0 when it names none */
  uint32_t play_count;   /* stage clips: <play>s; props clips: <prop>s (hrt_project_prop_name) */
  uint32_t anchor_count; /* hrt_project_anchor */
  uint32_t sound_count;  /* hrt_project_sound */
  uint32_t meta_count;   /* hrt_project_meta */
  uint32_t skin_group_count, skin_count; /* hrt_project_skin_group, hrt_project_skin */
} hrt_clip_info;

HRT_API hrt_status hrt_project_clip_count(const hrt_project* project, uint32_t* out_count);
HRT_API hrt_status hrt_project_clip_info(const hrt_project* project, uint32_t clip, hrt_clip_info* out_info);
/* HRT_ERROR_NOT_FOUND when no clip has that name. */
HRT_API hrt_status hrt_project_find_clip(const hrt_project* project, const char* name, uint32_t* out_clip);
/* Name of <prop> `prop` of a props clip (the name hrt_instance_attach_prop takes). */
HRT_API hrt_status hrt_project_prop_name(const hrt_project* project, uint32_t clip, uint32_t prop,
                                         const char** out_name);

typedef struct {
  const char* node; /* the anchor node */
  const char* play; /* the play it belongs to ("" when any) */
} hrt_anchor_info;
HRT_API hrt_status hrt_project_anchor(const hrt_project* project, uint32_t clip, uint32_t anchor,
                                      hrt_anchor_info* out_anchor);

typedef struct {
  const char* name; /* file name, as in stage.xml */
  const char* path; /* the file on disk (folder exports), or null when there is none */
  float time;       /* the frame it starts at */
} hrt_sound_info;
HRT_API hrt_status hrt_project_sound(const hrt_project* project, uint32_t clip, uint32_t sound,
                                     hrt_sound_info* out_sound);

typedef struct {
  const char *name, *value, *node, *play; /* node and play are "" for clip metadata */
} hrt_meta_info;
HRT_API hrt_status hrt_project_meta(const hrt_project* project, uint32_t clip, uint32_t meta, hrt_meta_info* out_meta);

/* Skin groups and skins of a clip (names are what hrt_instance_set_skin takes). */
HRT_API hrt_status hrt_project_skin_group(const hrt_project* project, uint32_t clip, uint32_t group,
                                          const char** out_name);
HRT_API hrt_status hrt_project_skin(const hrt_project* project, uint32_t clip, uint32_t skin, const char** out_name);

/* ---- textures ------------------------------------------------------------------------------ */

/* A sprite sheet at one resolution: the texture that hrt_batch.sheet names. */
typedef struct {
  const char* name;       /* the sheet's name */
  const char* resolution; /* the resolution's name (hrt_instance_set_resolution) */
  const char* file_path;  /* the PNG on disk, or null (archives, packed or embedded sheets) */
  const uint8_t* png;     /* the PNG file's bytes when embedded in a .hrt file, else null */
  size_t png_size;
  int32_t width, height;  /* pixels */
} hrt_sheet_info;

HRT_API hrt_status hrt_project_sheet_count(const hrt_project* project, uint32_t* out_count);
HRT_API hrt_status hrt_project_sheet_info(const hrt_project* project, uint32_t sheet, hrt_sheet_info* out_info);
/* Decodes sheet `sheet` (whatever its source) into `rgba`: premultiplied RGBA8, rows top to
 * bottom, width·height·4 bytes. *out_width and *out_height are set even when the buffer is too
 * small (HRT_ERROR_BUFFER_TOO_SMALL), so a first call with a null buffer asks the size; the
 * project keeps what that call decoded for the next call on the same sheet, which then only
 * copies it. */
HRT_API hrt_status hrt_project_sheet_pixels(const hrt_project* project, uint32_t sheet, uint8_t* rgba,
                                            size_t capacity, int32_t* out_width, int32_t* out_height);

/* ---- bounds -------------------------------------------------------------------------------- */

typedef struct {
  double x0, y0, x1, y1; /* world units, y up */
  int32_t empty;         /* 1 when nothing is drawn (then x0 > x1) */
} hrt_bounds;

/* The union of the bounds of every whole frame of a stage clip at a resolution (null or "": the
 * first). HRT_ERROR_NOT_FOUND for a resolution no sheet has. */
HRT_API hrt_status hrt_project_clip_bounds(const hrt_project* project, uint32_t clip, const char* resolution,
                                           hrt_bounds* out_bounds);

/* ---- instances ----------------------------------------------------------------------------- */

typedef struct hrt_instance hrt_instance;

/* Any number of instances may share a project; each holds a reference to it. */
HRT_API hrt_status hrt_instance_create(hrt_project* project, hrt_instance** out_instance);
HRT_API hrt_status hrt_instance_destroy(hrt_instance* instance);
/* The project the instance plays (not retained for the caller). */
HRT_API hrt_status hrt_instance_project(const hrt_instance* instance, hrt_project** out_project);

typedef enum {
  HRT_PLAY_ONCE = 0,      /* plays the range once, then holds its end */
  HRT_PLAY_LOOP = 1,      /* starts again after each pass */
  HRT_PLAY_PING_PONG = 2, /* forward, backward, forward …; each direction is one pass */
  HRT_PLAY_STATIC = 3     /* holds first_frame (1 when 0) */
} hrt_play_mode;

/* Mirrors hrt::PlayOptions (include/hrt/timeline.hpp). hrt_play_options_default fills the
 * defaults; a null options pointer means the defaults. */
typedef struct {
  int32_t mode;         /* hrt_play_mode; default HRT_PLAY_LOOP */
  uint32_t passes;      /* LOOP, PING_PONG: passes before the clip ends; 0 = forever */
  int32_t reverse;      /* nonzero: the first pass runs backwards */
  double first_frame;   /* 1-based; 0: 1 */
  double last_frame;    /* 0: the clip's last frame */
  double speed;         /* default 1 */
  double frame_rate;    /* 0: the export's play@framerate, else the instance's default (24) */
  int32_t whole_frames; /* nonzero: show whole frames only (floor), like Toon Boom's Unity plugin */
} hrt_play_options;

HRT_API hrt_status hrt_play_options_default(hrt_play_options* out_options);

/* Builds now what playing stage clip `clip` with the current looks (resolution, skins) needs, so
 * that a later play, queue or crossfade of it costs no more than a frame (the clip's shared data
 * is built once per project, then this instance's state). Optional: otherwise it is built on
 * first use. HRT_ERROR_NOT_FOUND: no such clip; HRT_ERROR_INVALID_ARGUMENT: a props clip. */
HRT_API hrt_status hrt_instance_prepare(hrt_instance* instance, const char* clip);
/* Starts a stage clip now (the queue is cleared). */
HRT_API hrt_status hrt_instance_play(hrt_instance* instance, const char* clip, const hrt_play_options* options);
/* Plays `clip` once the current clip (and everything queued before it) ends. */
HRT_API hrt_status hrt_instance_queue(hrt_instance* instance, const char* clip, const hrt_play_options* options);
HRT_API hrt_status hrt_instance_clear_queue(hrt_instance* instance);
/* Blends from what plays now to `clip` (same skeletons) over `seconds`. */
HRT_API hrt_status hrt_instance_crossfade(hrt_instance* instance, const char* clip, double seconds,
                                          const hrt_play_options* options);
/* Jumps to a frame of the current pass; fires no events. HRT_ERROR_STATE when nothing plays. */
HRT_API hrt_status hrt_instance_seek(hrt_instance* instance, double frame);
HRT_API hrt_status hrt_instance_set_speed(hrt_instance* instance, double speed);
HRT_API hrt_status hrt_instance_set_paused(hrt_instance* instance, int32_t paused);
/* Frame rate of clips whose options and export name none (default 24). */
HRT_API hrt_status hrt_instance_set_default_frame_rate(hrt_instance* instance, double frames_per_second);
/* A marker event with `id` whenever the playhead reaches `frame` of stage clip `clip`. */
HRT_API hrt_status hrt_instance_add_marker(hrt_instance* instance, const char* clip, double frame, uint32_t id);
HRT_API hrt_status hrt_instance_clear_markers(hrt_instance* instance);

typedef enum {
  HRT_EVENT_CLIP_STARTED = 0,
  HRT_EVENT_CLIP_LOOPED = 1,
  HRT_EVENT_CLIP_ENDED = 2,
  HRT_EVENT_SOUND = 3,
  HRT_EVENT_MARKER = 4
} hrt_event_type;

typedef struct {
  int32_t type;          /* hrt_event_type */
  uint32_t clip;         /* the clip it belongs to */
  const char* clip_name;
  double frame;          /* the frame at which it happened */
  double seconds_ago;    /* how long before the end of this update it happened (>= 0) */
  uint32_t prop;         /* events of a prop's own playback: its prop id, else HRT_NO_INDEX */
  uint32_t marker;       /* MARKER: the id given to hrt_instance_add_marker */
  /* SOUND: the file name, the file on disk (null when there is none, e.g. in a .tbg) and the
   * seconds into the file to start at. */
  const char* sound_name;
  const char* sound_path;
  double sound_offset;
} hrt_event;

/* Advances time by `seconds` and evaluates the new frame. *out_events (may be null when
 * *out_count is 0) holds the events of this step in the order they happened. */
HRT_API hrt_status hrt_instance_update(hrt_instance* instance, double seconds, const hrt_event** out_events,
                                       size_t* out_count);

/* The clip shown (the crossfade target while fading), or HRT_NO_INDEX before any play. */
HRT_API hrt_status hrt_instance_clip(const hrt_instance* instance, uint32_t* out_clip);
HRT_API hrt_status hrt_instance_frame(const hrt_instance* instance, double* out_frame);
HRT_API hrt_status hrt_instance_frame_rate(const hrt_instance* instance, double* out_frames_per_second);
/* *out_playing: 0 before play and once a finite clip has ended. */
HRT_API hrt_status hrt_instance_playing(const hrt_instance* instance, int32_t* out_playing);
HRT_API hrt_status hrt_instance_paused(const hrt_instance* instance, int32_t* out_paused);
HRT_API hrt_status hrt_instance_crossfading(const hrt_instance* instance, int32_t* out_crossfading);

/* ---- looks ---------------------------------------------------------------------------------- */

/* Sprite-sheet resolution by name (that one where a sheet has it, else that sheet's first; ""
 * is the first of every sheet). HRT_ERROR_NOT_FOUND when no sheet of the project has the name;
 * the resolution in use then stays. (Earlier builds fell back to the first silently; the
 * signature is unchanged.) */
HRT_API hrt_status hrt_instance_set_resolution(hrt_instance* instance, const char* resolution);
/* Shows skin `skin` of skin group `group`; an empty skin name shows every skin again. */
HRT_API hrt_status hrt_instance_set_skin(hrt_instance* instance, const char* group, const char* skin);

typedef struct {
  int32_t mesh_step; /* discretization step of bone-deformed drawings (default 20) */
  float tint[4];     /* straight RGBA 0…1 multiplying every vertex colour (default 1, 1, 1, 1) */
} hrt_draw_settings;
HRT_API hrt_status hrt_draw_settings_default(hrt_draw_settings* out_settings);
HRT_API hrt_status hrt_instance_set_draw_settings(hrt_instance* instance, const hrt_draw_settings* settings);

/* ---- draw data ----------------------------------------------------------------------------- */

/* A vertex is split over four streams of the same length: where it is (rewritten every frame),
 * its colour (rewritten when an opacity or the tint changes), its texture coordinates (rewritten
 * only when the draw list changes) and where it falls in a matte. */
typedef struct {
  float x, y;           /* world position, y up, skinned: exactly hrt::VertexPosition, 8 bytes */
} hrt_vertex_position;

typedef struct {
  uint8_t r, g, b, a;   /* premultiplied colour (tint × opacity): exactly hrt::VertexColor, 4 bytes */
} hrt_vertex_color;

typedef struct {
  float u, v;           /* texture coordinates in the batch's sheet, 0…1 from the image's top-left:
                         * exactly hrt::VertexUv, 8 bytes */
} hrt_vertex_uv;

typedef struct {
  float mu, mv;         /* matte texture coordinates (masked batches; 0 otherwise): hrt::MatteCoord */
} hrt_matte_coord;

typedef enum { HRT_MASK_NONE = 0, HRT_MASK_CUTTER = 1, HRT_MASK_INVERSE_CUTTER = 2 } hrt_mask_mode;

/* Consecutive triangles with one texture and one mask setting, exactly hrt::RenderBatch (36 bytes). */
typedef struct {
  uint32_t sheet;          /* texture: hrt_project_sheet_info */
  uint32_t first_index;    /* into hrt_draw_data.indices */
  uint32_t index_count;
  uint8_t mask;            /* hrt_mask_mode: NONE, CUTTER (× 1 − matte α), INVERSE_CUTTER (× matte α) */
  uint8_t pad[3];
  uint32_t matte_sheet;    /* texture of the matte */
  float matte_rect[4];     /* the matte sprite's UV rect u0, v0, u1, v1: clamp matte UVs to it */
} hrt_batch;

/* One frame's draw data in three parts. Upload the dynamic part every frame, the colours when
 * color_version differs from the one you last uploaded, and the static part when static_version
 * does. Versions are never shared by two instances. */
typedef struct {
  /* dynamic: rewritten every frame */
  const hrt_vertex_position* positions;
  const hrt_matte_coord* matte_coords; /* only [masked_first, masked_end) change from frame to frame;
                                        * the others stay 0 */
  uint32_t vertex_count;               /* of positions, matte_coords, colors and uvs each */
  uint32_t masked_first, masked_end;   /* the vertices of masked draws (empty: none) */
  /* rewritten when a drawing's opacity or the tint changes, or the static part does */
  const hrt_vertex_color* colors;
  uint64_t color_version;
  /* static: rewritten only when what is drawn changes (draws, sprites, masks, winding) */
  const hrt_vertex_uv* uvs;
  const uint32_t* indices;   /* triangles, counter-clockwise in world space */
  uint32_t index_count;
  const hrt_batch* batches;  /* in draw order, back to front */
  uint32_t batch_count;
  uint64_t static_version;
} hrt_draw_data;

/* Draw data of the current frame (props spliced in under their anchors): pointers into the
 * instance's own buffers, valid until its next update or change. HRT_ERROR_STATE before play. */
HRT_API hrt_status hrt_instance_draw_data(hrt_instance* instance, hrt_draw_data* out_data);

/* ---- anchors, locators, metadata ------------------------------------------------------------ */

typedef struct {
  double x, y, z;
  double rotation_degrees; /* counter-clockwise */
  double scale_x, scale_y;
} hrt_locator;

/* World transform of the first node so named at the current frame; HRT_ERROR_NOT_FOUND when the
 * current clip has no such node. */
HRT_API hrt_status hrt_instance_locator(const hrt_instance* instance, const char* node, hrt_locator* out_locator);
/* Anchors of the current clip. */
HRT_API hrt_status hrt_instance_anchor_count(const hrt_instance* instance, uint32_t* out_count);
HRT_API hrt_status hrt_instance_anchor(const hrt_instance* instance, uint32_t anchor, hrt_anchor_info* out_anchor);
/* Value of the current clip's metadata `name` (of `node` when not null), "" when absent. */
HRT_API hrt_status hrt_instance_meta_value(const hrt_instance* instance, const char* name, const char* node,
                                           const char** out_value);

/* ---- props ---------------------------------------------------------------------------------- */

/* Attaches prop `prop` of props clip `props_clip` to anchor node `anchor_node` (of play
 * `parent_play`, or any play when null). It is drawn just under the anchor's drawing and shows
 * its frame 1 until hrt_instance_play_prop gives it time of its own. */
HRT_API hrt_status hrt_instance_attach_prop(hrt_instance* instance, const char* props_clip, const char* prop,
                                            const char* anchor_node, const char* parent_play, uint32_t* out_prop);
HRT_API hrt_status hrt_instance_play_prop(hrt_instance* instance, uint32_t prop, const hrt_play_options* options);
HRT_API hrt_status hrt_instance_detach_prop(hrt_instance* instance, uint32_t prop);
/* *out_shown: 1 when the prop is attached and its anchor is in the current clip. */
HRT_API hrt_status hrt_instance_prop_shown(const hrt_instance* instance, uint32_t prop, int32_t* out_shown);

/* ---- queries -------------------------------------------------------------------------------- */

typedef struct {
  double x, y;
} hrt_point;

/* Bounds of the current draw data. */
HRT_API hrt_status hrt_instance_bounds(hrt_instance* instance, hrt_bounds* out_bounds);
/* Convex hull of what is drawn, counter-clockwise (the instance's buffer). */
HRT_API hrt_status hrt_instance_convex_hull(hrt_instance* instance, const hrt_point** out_points, size_t* out_count);
/* A node of the current clip's skeletons, for drawing them (the player's and viewer's overlay). */
typedef struct {
  double x, y;       /* the node's pivot in world units this frame (hrt_instance_locator's x, y) */
  const char* name;  /* the node's name */
  uint32_t parent;   /* its parent's index in the same array, or HRT_NO_INDEX for a root */
  int32_t in_matte;  /* 1 inside a cutter's matte or a deformation's bone chain: never drawn
                      * itself (a chain's bones are in hrt_instance_bones) */
} hrt_joint;
/* Every node of every play of the current clip, in pose order (the index hrt_node_hit.pose_index
 * gives), in the instance's buffer: valid until the instance next changes. Props are not included. */
HRT_API hrt_status hrt_instance_skeleton(hrt_instance* instance, const hrt_joint** out_joints, size_t* out_count);
/* A deformation bone of the current clip, at rest and as the frame bends it. */
typedef struct {
  hrt_point rest_start, rest_end; /* where the bone lies at rest, world units */
  hrt_point start, end;           /* where it lies this frame */
  uint32_t joint;                 /* its node, as an index into hrt_instance_skeleton's array */
  uint32_t parent;                /* its parent bone's index in the same array, or HRT_NO_INDEX */
} hrt_bone;
/* The current clip's deformation bones (none for a clip without deformers), in the instance's
 * buffer: valid until the instance next changes. Props are not included. */
HRT_API hrt_status hrt_instance_bones(hrt_instance* instance, const hrt_bone** out_bones, size_t* out_count);
/* What hrt_instance_node_at found. */
typedef struct {
  const char* node_name; /* the node whose drawing it is, or null when nothing is drawn there */
  uint32_t node;         /* its skeleton node index, or HRT_NO_INDEX */
  uint32_t pose_index;   /* its place in the pose of the clip (or of the prop), or HRT_NO_INDEX */
  uint32_t prop;         /* the prop id when the drawing is a prop's, else HRT_NO_INDEX */
} hrt_node_hit;

/* The drawing in front at world point (x, y), by its triangles (masks are not considered).
 * Nothing drawn there is not an error: node_name is null and the indices HRT_NO_INDEX. */
HRT_API hrt_status hrt_instance_node_at(hrt_instance* instance, double x, double y, hrt_node_hit* out_hit);

#ifdef __cplusplus
}
#endif

#endif /* HRT_H */
