/*
 * insn_profile.c - QEMU TCG plugin (system or user mode, plugin API v1,
 * QEMU >= 4.2): counts executed guest instructions per translation block and
 * writes "start_address instructions_per_block executions" lines at exit,
 * plus the total. profile.sh maps the addresses to functions of the ELF.
 *
 *   qemu-system-arm ... -plugin ./insn_profile.so,out=profile.txt
 *
 * Only the few API declarations it needs are written out below (the QEMU
 * development header is not packaged everywhere); they follow the documented
 * plugin ABI of include/qemu/qemu-plugin.h.
 */
#include <inttypes.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef uint64_t qemu_plugin_id_t;
typedef struct {
    const char *target_name;
    struct { int min; int cur; } version;
    bool system_emulation;
    union { struct { int smp_vcpus; int max_vcpus; } system; };
} qemu_info_t;
struct qemu_plugin_tb;
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb *tb);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void *userdata);
void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
void qemu_plugin_register_vcpu_tb_exec_inline(struct qemu_plugin_tb *tb, enum qemu_plugin_op op,
                                              void *ptr, uint64_t imm);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb *tb);
uint64_t qemu_plugin_tb_vaddr(const struct qemu_plugin_tb *tb);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void *userdata);
void qemu_plugin_outs(const char *string);

#define EXPORT __attribute__((visibility("default")))
EXPORT int qemu_plugin_version = 1;

typedef struct block {
    uint64_t vaddr;
    uint64_t insns;
    uint64_t count; /* incremented inline by the translated code */
} block;

/* Blocks live in chunks that never move (the generated code holds pointers). */
#define CHUNK 4096
typedef struct chunk {
    block b[CHUNK];
    size_t used;
    struct chunk *next;
} chunk;

static chunk *chunks;
static uint64_t total;
static const char *out_path = "insn_profile.txt";

static block *new_block(void)
{
    if (chunks == NULL || chunks->used == CHUNK) {
        chunk *c = calloc(1, sizeof *c);
        if (c == NULL) abort();
        c->next = chunks;
        chunks = c;
    }
    return &chunks->b[chunks->used++];
}

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    block *b = new_block();
    (void)id;
    b->vaddr = qemu_plugin_tb_vaddr(tb);
    b->insns = qemu_plugin_tb_n_insns(tb);
    qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, &b->count, 1);
    qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, &total, b->insns);
}

static void at_exit_dump(qemu_plugin_id_t id, void *u)
{
    FILE *f = fopen(out_path, "w");
    chunk *c;
    char msg[96];
    (void)id;
    (void)u;
    if (f != NULL) {
        for (c = chunks; c != NULL; c = c->next) {
            size_t i;
            for (i = 0; i < c->used; i++)
                if (c->b[i].count != 0)
                    fprintf(f, "0x%" PRIx64 " %" PRIu64 " %" PRIu64 "\n", c->b[i].vaddr, c->b[i].insns,
                            c->b[i].count);
        }
        fprintf(f, "total %" PRIu64 "\n", total);
        fclose(f);
    }
    snprintf(msg, sizeof msg, "insn_profile: %" PRIu64 " instructions\n", total);
    qemu_plugin_outs(msg);
}

EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc, char **argv);
EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc, char **argv)
{
    int i;
    (void)info;
    for (i = 0; i < argc; i++)
        if (strncmp(argv[i], "out=", 4) == 0) out_path = argv[i] + 4;
    qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
    qemu_plugin_register_atexit_cb(id, at_exit_dump, NULL);
    return 0;
}
