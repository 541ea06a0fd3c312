// The WebAssembly modules have no main(): JavaScript calls the C API (capi/hrt.h) directly. This
// file only pins the struct layouts that web/src/layout.mjs reads, so that a change to hrt.h that
// moves a field fails the web build instead of making the JS side read garbage.
#include <cstddef>

#include "hrt/hrt.h"

#define HRT_AT(type, field, offset) static_assert(offsetof(type, field) == (offset), #type "." #field)
static_assert(sizeof(void*) == 4, "the web build is wasm32");

static_assert(sizeof(hrt_clip_info) == 40);
HRT_AT(hrt_clip_info, kind, 4);
HRT_AT(hrt_clip_info, length, 8);
HRT_AT(hrt_clip_info, frame_rate, 12);
HRT_AT(hrt_clip_info, play_count, 16);
HRT_AT(hrt_clip_info, sound_count, 24);
HRT_AT(hrt_clip_info, skin_group_count, 32);
HRT_AT(hrt_clip_info, skin_count, 36);

static_assert(sizeof(hrt_sheet_info) == 28);
HRT_AT(hrt_sheet_info, resolution, 4);
HRT_AT(hrt_sheet_info, png_size, 16);
HRT_AT(hrt_sheet_info, width, 20);
HRT_AT(hrt_sheet_info, height, 24);

static_assert(sizeof(hrt_sound_info) == 12);
HRT_AT(hrt_sound_info, path, 4);
HRT_AT(hrt_sound_info, time, 8);

static_assert(sizeof(hrt_bounds) == 40);
HRT_AT(hrt_bounds, y1, 24);
HRT_AT(hrt_bounds, empty, 32);

static_assert(sizeof(hrt_play_options) == 56);
HRT_AT(hrt_play_options, passes, 4);
HRT_AT(hrt_play_options, reverse, 8);
HRT_AT(hrt_play_options, first_frame, 16);
HRT_AT(hrt_play_options, last_frame, 24);
HRT_AT(hrt_play_options, speed, 32);
HRT_AT(hrt_play_options, frame_rate, 40);
HRT_AT(hrt_play_options, whole_frames, 48);

static_assert(sizeof(hrt_event) == 56);
HRT_AT(hrt_event, clip, 4);
HRT_AT(hrt_event, clip_name, 8);
HRT_AT(hrt_event, frame, 16);
HRT_AT(hrt_event, seconds_ago, 24);
HRT_AT(hrt_event, prop, 32);
HRT_AT(hrt_event, marker, 36);
HRT_AT(hrt_event, sound_name, 40);
HRT_AT(hrt_event, sound_path, 44);
HRT_AT(hrt_event, sound_offset, 48);

static_assert(sizeof(hrt_draw_data) == 64);
HRT_AT(hrt_draw_data, positions, 0);
HRT_AT(hrt_draw_data, matte_coords, 4);
HRT_AT(hrt_draw_data, vertex_count, 8);
HRT_AT(hrt_draw_data, masked_first, 12);
HRT_AT(hrt_draw_data, masked_end, 16);
HRT_AT(hrt_draw_data, colors, 20);
HRT_AT(hrt_draw_data, color_version, 24);   // uint64_t: 8-aligned
HRT_AT(hrt_draw_data, uvs, 32);
HRT_AT(hrt_draw_data, indices, 36);
HRT_AT(hrt_draw_data, index_count, 40);
HRT_AT(hrt_draw_data, batches, 44);
HRT_AT(hrt_draw_data, batch_count, 48);
HRT_AT(hrt_draw_data, static_version, 56);  // uint64_t: 4 bytes of padding before it

static_assert(sizeof(hrt_batch) == 36);
HRT_AT(hrt_batch, first_index, 4);
HRT_AT(hrt_batch, index_count, 8);
HRT_AT(hrt_batch, mask, 12);
HRT_AT(hrt_batch, matte_sheet, 16);
HRT_AT(hrt_batch, matte_rect, 20);

static_assert(sizeof(hrt_vertex_position) == 8);
HRT_AT(hrt_vertex_position, y, 4);
static_assert(sizeof(hrt_vertex_color) == 4);
HRT_AT(hrt_vertex_color, r, 0);
HRT_AT(hrt_vertex_color, g, 1);
HRT_AT(hrt_vertex_color, b, 2);
HRT_AT(hrt_vertex_color, a, 3);
static_assert(sizeof(hrt_vertex_uv) == 8);
HRT_AT(hrt_vertex_uv, v, 4);
static_assert(sizeof(hrt_matte_coord) == 8);
HRT_AT(hrt_matte_coord, mv, 4);

static_assert(sizeof(hrt_locator) == 48);
HRT_AT(hrt_locator, rotation_degrees, 24);
HRT_AT(hrt_locator, scale_y, 40);

static_assert(sizeof(hrt_node_hit) == 16);
HRT_AT(hrt_node_hit, node, 4);
HRT_AT(hrt_node_hit, prop, 12);

static_assert(sizeof(hrt_anchor_info) == 8);
static_assert(sizeof(hrt_draw_settings) == 20);
HRT_AT(hrt_draw_settings, tint, 4);

static_assert(sizeof(hrt_open_options) == 12);
HRT_AT(hrt_open_options, clips, 4);
HRT_AT(hrt_open_options, clip_count, 8);
static_assert(sizeof(hrt_joint) == 32);
HRT_AT(hrt_joint, name, 16);
HRT_AT(hrt_joint, parent, 20);
HRT_AT(hrt_joint, in_matte, 24);

static_assert(sizeof(hrt_bone) == 72);
HRT_AT(hrt_bone, rest_end, 16);
HRT_AT(hrt_bone, start, 32);
HRT_AT(hrt_bone, end, 48);
HRT_AT(hrt_bone, joint, 64);
HRT_AT(hrt_bone, parent, 68);
