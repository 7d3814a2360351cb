/*
 * crpfb_fields.h - the field table of the public structs a binding mirrors.
 *
 * For every field of crpfb_config (nested option structs spelt
 * "followup.candidates"), crpfb_result, crpfb_stream_config,
 * crpfb_window_result, crpfb_calibration and crpfb_event: its struct, name,
 * offset, size and kind, as this library was compiled. A binding checks its
 * own mirror against it (or builds the mirror from it), so a field moved,
 * swapped or resized fails loudly instead of reading the wrong bytes.
 */
#ifndef CRPFB_FIELDS_H
#define CRPFB_FIELDS_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum crpfb_field_kind {
    CRPFB_FIELD_U32 = 1,  /* uint32_t */
    CRPFB_FIELD_I32 = 2,  /* int32_t, an enum stored as int32_t, or crpfb_status */
    CRPFB_FIELD_U64 = 3,  /* uint64_t */
    CRPFB_FIELD_F64 = 4,  /* double */
    CRPFB_FIELD_SIZE = 5, /* size_t */
    CRPFB_FIELD_INT = 6,  /* int */
    CRPFB_FIELD_UINT = 7, /* unsigned */
    CRPFB_FIELD_PTR = 8   /* a pointer (data or function) */
} crpfb_field_kind;

typedef struct crpfb_field {
    const char *type;   /* "crpfb_config", ... */
    const char *name;   /* "sample_rate", "followup.candidates", ... */
    uint32_t offset;    /* offsetof in the outermost struct */
    uint32_t size;      /* sizeof the field */
    int32_t kind;       /* a crpfb_field_kind */
} crpfb_field;

/* The table and its length (*count may be NULL); its order is each struct's
 * field order, structs one after the other. */
const crpfb_field *crpfb_fields(size_t *count);

/* sizeof of one of the structs named in the table (0 for another name). */
size_t crpfb_struct_size(const char *type);

#ifdef __cplusplus
}
#endif

#endif /* CRPFB_FIELDS_H */
