/* The C interface between spax and its OpenImageIO plugin (libspax_photo.so, photo_plugin.cpp).
   Debian 12's OpenImageIO links some 250 libraries and costs a process 0.35 s to start, so spax
   does not link it: formats/images/photo_input.cpp opens the plugin with dlopen the first time a
   photograph that is not a PNG is read. A C struct, so nothing C++ crosses the boundary. */
#ifndef SPAX_PHOTO_PLUGIN_H
#define SPAX_PHOTO_PLUGIN_H
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SPAX_PHOTO_PLUGIN_VERSION 2

struct SpaxPhoto {
  uint32_t width, height, channels; /* channels 1 (grey) or 3 (RGB); alpha is dropped */
  int bits;                         /* 8 or 16: the values as the file stores them; 32: floating point */
  uint16_t* values;                 /* integer files: interleaved, row 0 at the top; freed by spax_photo_free */
  float* floats;                    /* floating-point files (EXR, Radiance HDR, float TIFF): the same, as stored */
  double exposure_s, f_number, iso; /* from the file's metadata (EXIF), NaN where absent */
  int raw;                          /* 1: camera raw, demosaiced to linear camera RGB */
  char format[32];                  /* OpenImageIO's name of the file's format ("jpeg", "raw", ...) */
};

/* 0 on success; otherwise 1 with a message (no file name) in error[0..error_size). */
typedef int (*SpaxPhotoRead)(const char* path, struct SpaxPhoto* out, char* error, size_t error_size);
typedef void (*SpaxPhotoFree)(struct SpaxPhoto* photo);
typedef int (*SpaxPhotoVersion)(void);

int spax_photo_read(const char* path, struct SpaxPhoto* out, char* error, size_t error_size);
void spax_photo_free(struct SpaxPhoto* photo);
int spax_photo_version(void);

#ifdef __cplusplus
}
#endif
#endif
