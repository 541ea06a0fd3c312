/* hrt_import.h — the importer's part of hrt's C API (libhrt_import; docs/c-api.md).
 *
 * Opens exports as Toon Boom Harmony writes them: a folder (stage.xml …), a .tbg archive, or a
 * compiled .hrt, told apart by content (a .tbg or .hrt in memory by its first bytes, "PK" or the
 * .hrt magic), and reads the files of an export. The projects it makes are the runtime's
 * hrt_project (<hrt/hrt.h>): everything else is there. A game that ships only .hrt files needs
 * neither this header nor libhrt_import. */
#ifndef HRT_IMPORT_H
#define HRT_IMPORT_H

#include "hrt/hrt.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Reads and compiles an export (or opens a .hrt). hrt_last_error names the file and line (XML)
 * or byte offset (.hrt, archives) of the first error, whose status says what kind it is:
 * HRT_ERROR_NOT_FOUND (no such path or file of the export), IO, PARSE (malformed XML or value),
 * INCONSISTENT (files that do not fit together), CORRUPT (a damaged archive, PNG or .hrt),
 * UNSUPPORTED (not an export), LIMIT (hrt_open_options' limits); warnings: hrt_project_warning. */
HRT_API hrt_status hrt_import_open(const char* path, const hrt_open_options* options, hrt_project** out_project);
/* The same from the bytes of one .tbg or .hrt file, which are copied. `name` (may be null) names
 * the input in messages. A .tbg's sheet images are kept in the project (there is no file to read
 * them from later); hrt_project_read_file has no export to read from. */
HRT_API hrt_status hrt_import_open_memory(const void* data, size_t size, const char* name,
                                          const hrt_open_options* options, hrt_project** out_project);
/* The same through a reader (<hrt/hrt.h>); a .tbg is read whole, up to the load limits. */
HRT_API hrt_status hrt_import_open_reader(const hrt_reader* reader, const char* name,
                                          const hrt_open_options* options, hrt_project** out_project);

/* The bytes of one file of the export the project was loaded from, whatever its container (folder,
 * .tbg archive, or the export a .hrt file refers to): e.g. a sound's "audio/<name>", which
 * hrt_sound_info.path cannot give for an archive. relative_path may not leave the export. *out_size
 * is set even when the buffer is too small (HRT_ERROR_BUFFER_TOO_SMALL), so a first call with a
 * null buffer asks the size. Each call reads the file anew: read sounds once, at load.
 * HRT_ERROR_NOT_FOUND: the file is missing; HRT_ERROR_INVALID_ARGUMENT: the path leaves the export;
 * HRT_ERROR_IO: it is unreadable; HRT_ERROR_UNSUPPORTED: the project has no export to read. */
HRT_API hrt_status hrt_project_read_file(const hrt_project* project, const char* relative_path, uint8_t* buffer,
                                         size_t capacity, size_t* out_size);

/* One file of a .tbg archive held in memory (e.g. the bytes given to hrt_import_open_memory, read
 * from an engine's pak file): a sound's "audio/<name>", which hrt_project_read_file cannot give for
 * a project opened from memory (it has no export beside it). `name` (may be null) names the
 * archive in messages. The size protocol and the path rules are hrt_project_read_file's; bytes
 * that are not a ZIP archive give HRT_ERROR_UNSUPPORTED, a damaged one HRT_ERROR_CORRUPT. */
HRT_API hrt_status hrt_import_read_archive_file(const void* data, size_t size, const char* name,
                                                const char* relative_path, uint8_t* buffer, size_t capacity,
                                                size_t* out_size);


/* ---- outline polygons (they unite triangles with polyclipping, which the runtime does not link) */

/* Outline polygons of what is drawn: computes them and gives their number; read each with
 * hrt_instance_outline_polygon (valid until the instance next changes). */
HRT_API hrt_status hrt_instance_outline_polygons(hrt_instance* instance, uint32_t* out_polygon_count);
HRT_API hrt_status hrt_instance_outline_polygon(const hrt_instance* instance, uint32_t polygon,
                                                const hrt_point** out_points, size_t* out_count);

#ifdef __cplusplus
}
#endif

#endif /* HRT_IMPORT_H */
