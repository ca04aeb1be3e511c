/*
 * insn_count_plugin.c - a QEMU TCG plugin that counts the guest instructions
 * executed in each control period of a bench image, and which functions
 * they belong to.
 *
 * A period runs from the first instruction at address `begin` (the entry of
 * the image's period-begin marker function) to the next instruction at
 * address `end` (the period-end marker's entry), the `end` instruction
 * excluded. Instruction counts are exact and repeatable: QEMU executes the
 * same guest instructions for the same image every run.
 *
 * Arguments (qemu-system-arm -plugin libnsnt_insn_count.so,begin=0x..,end=0x..,...):
 *   begin=ADDR  address of the first instruction of a period (hex or decimal)
 *   end=ADDR    address of the instruction that ends it
 *   syms=FILE   optional: the image's functions, one "START END NAME" a line
 *               (hex addresses, END one past the last byte); instructions of a
 *               period are attributed to the function whose range holds them
 *   out=FILE    where the report goes (default: QEMU's log, stderr)
 *
 * Report, one "key value" a line:
 *   periods N | sum S | mean M | max X | min Y | unmatched U
 *   func COUNT NAME   (one line per function executed inside periods,
 *                      largest first; "(none)" for addresses outside every range)
 *   class COUNT NAME  (one line per instruction class of insn_class_names,
 *                      executed inside periods: the instruction mix)
 * "unmatched" counts markers out of order (a begin inside a period, an end
 * outside one); a correct image has 0. The classes sort ARMv7-M
 * instructions by their disassembly's mnemonic into what costs differently
 * on other cores (bench/qemu_insn/insn_bench.py turns the mix into a cycle
 * estimate): float arithmetic, float divide, float square root, other float
 * instructions (moves, loads, stores, compares), branches (calls and returns
 * included), integer loads and stores, and everything else.
 *
 * How it counts: at translation each block is cut into segments at the
 * marker instructions; a callback on each segment's first instruction adds
 * the segment's length (and its per-function share, worked out once at
 * translation) to the open period. One callback per segment, not per
 * instruction, keeps the run fast. A segment is entered at its first
 * instruction only: the image has no interrupts that could end a block early.
 */
#define _POSIX_C_SOURCE 200809L /* strdup */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qemu_plugin_api.h"

QEMU_PLUGIN_EXPORT int qemu_plugin_version = QEMU_PLUGIN_VERSION;

enum marker {
    MARK_NONE = 0,
    MARK_BEGIN = 1,
    MARK_END = 2
};

enum insn_class {
    CLASS_FP_ARITH = 0, /* vadd vsub vmul vnmul vfma vfms vfnma vfnms vmla vmls vnmla vnmls vcvt */
    CLASS_FP_DIV,       /* vdiv */
    CLASS_FP_SQRT,      /* vsqrt */
    CLASS_FP_OTHER,     /* every other v* instruction: vldr vstr vmov vpush vpop vcmp vmrs vabs vneg ... */
    CLASS_BRANCH,       /* b<cond> bl blx bx cbz cbnz tbb tbh, and pop/ldr/ldm that load pc */
    CLASS_LOAD_STORE,   /* ldr* str* ldm* stm* push pop */
    CLASS_OTHER,        /* integer arithmetic, logic, moves, it, ... */
    N_CLASSES
};

static const char *const insn_class_names[N_CLASSES] = {"fp_arith", "fp_div",     "fp_sqrt", "fp_other",
                                                        "branch",   "load_store", "other"};

typedef struct {
    uint64_t start; /* first byte */
    uint64_t end;   /* one past the last byte */
    char *name;
    uint64_t count; /* instructions executed inside periods */
} function_t;

typedef struct {
    uint32_t function; /* index into g_functions; g_n_functions for none */
    uint32_t n_insns;
} share_t;

typedef struct {
    enum marker marker; /* the segment's first instruction is this marker */
    uint32_t n_insns;
    uint32_t per_class[N_CLASSES];
    uint32_t n_shares;
    share_t shares[]; /* per function, in address order */
} segment_t;

static uint64_t g_begin_addr;
static uint64_t g_end_addr;
static const char *g_out_path;
static function_t *g_functions; /* sorted by start, non-overlapping */
static uint32_t g_n_functions;
static uint64_t g_outside_count;          /* instructions in periods outside every function */
static uint64_t g_class_count[N_CLASSES]; /* instructions in periods, per class */

static int g_in_period;
static uint64_t g_current;
static uint64_t g_periods;
static uint64_t g_sum;
static uint64_t g_max;
static uint64_t g_min = UINT64_MAX;
static uint64_t g_unmatched;

/* Returns the index of the function holding addr, or g_n_functions. */
static uint32_t function_at(uint64_t addr)
{
    uint32_t lo = 0u, hi = g_n_functions;
    while (lo < hi) {
        const uint32_t mid = lo + (hi - lo) / 2u;
        if (addr < g_functions[mid].start) {
            hi = mid;
        } else if (addr >= g_functions[mid].end) {
            lo = mid + 1u;
        } else {
            return mid;
        }
    }
    return g_n_functions;
}

static void segment_exec(unsigned int vcpu_index, void *userdata)
{
    const segment_t *seg = userdata;
    uint32_t i;
    (void)vcpu_index;
    if (seg->marker == MARK_BEGIN) {
        if (g_in_period) {
            ++g_unmatched;
        }
        g_in_period = 1;
        g_current = 0u;
    } else if (seg->marker == MARK_END) {
        if (g_in_period) {
            ++g_periods;
            g_sum += g_current;
            if (g_current > g_max) {
                g_max = g_current;
            }
            if (g_current < g_min) {
                g_min = g_current;
            }
            g_in_period = 0;
        } else {
            ++g_unmatched;
        }
    }
    if (!g_in_period) {
        return;
    }
    g_current += seg->n_insns;
    for (i = 0u; i < N_CLASSES; ++i) {
        g_class_count[i] += seg->per_class[i];
    }
    for (i = 0u; i < seg->n_shares; ++i) {
        const share_t *s = &seg->shares[i];
        if (s->function < g_n_functions) {
            g_functions[s->function].count += s->n_insns;
        } else {
            g_outside_count += s->n_insns;
        }
    }
}

static enum marker marker_at(uint64_t addr)
{
    if (addr == g_begin_addr) {
        return MARK_BEGIN;
    }
    if (addr == g_end_addr) {
        return MARK_END;
    }
    return MARK_NONE;
}

static const char *const condition_codes[] = {"eq", "ne", "cs", "cc", "mi", "pl", "vs", "vc", "hi",
                                              "ls", "ge", "lt", "gt", "le", "hs", "lo", "al", NULL};

/* Returns 1 when mnemonic is base, or base with a condition code (inside an
 * IT block: "vaddeq", "popne", "bxeq"; a conditional branch: "bne"). */
static int is_form_of(const char *mnemonic, const char *base)
{
    const size_t n = strlen(base);
    const char *const *cc;
    if (strncmp(mnemonic, base, n) != 0) {
        return 0;
    }
    if (mnemonic[n] == '\0') {
        return 1;
    }
    for (cc = condition_codes; *cc != NULL; ++cc) {
        if (strcmp(mnemonic + n, *cc) == 0) {
            return 1;
        }
    }
    return 0;
}

static int is_form_of_one(const char *mnemonic, const char *const *bases)
{
    for (; *bases != NULL; ++bases) {
        if (is_form_of(mnemonic, *bases)) {
            return 1;
        }
    }
    return 0;
}

/* Returns the class of one instruction from its disassembly
 * ("vadd.f32 s0, s1, s2", "vaddeq.f32 s0, s0, s15", "beq.w #0x1a4", "pop {r4, pc}"). */
static enum insn_class classify(const char *disas)
{
    static const char *const fp_arith[] = {"vadd", "vsub", "vmul",  "vnmul", "vfma", "vfms",  "vfnma", "vfnms",
                                           "vmla", "vmls", "vnmla", "vnmls", "vcvt", "vcvtr", NULL};
    static const char *const branches[] = {"b", "bl", "blx", "bx", "cbz", "cbnz", "tbb", "tbh", NULL};
    char mnemonic[16];
    size_t n = 0u;
    while (disas[n] != '\0' && disas[n] != ' ' && disas[n] != '\t' && disas[n] != '.' && n + 1u < sizeof mnemonic) {
        mnemonic[n] = disas[n];
        ++n;
    }
    mnemonic[n] = '\0';
    if (mnemonic[0] == 'v') {
        if (is_form_of_one(mnemonic, fp_arith)) {
            return CLASS_FP_ARITH;
        }
        if (is_form_of(mnemonic, "vdiv")) {
            return CLASS_FP_DIV;
        }
        if (is_form_of(mnemonic, "vsqrt")) {
            return CLASS_FP_SQRT;
        }
        return CLASS_FP_OTHER;
    }
    if (is_form_of_one(mnemonic, branches)) {
        return CLASS_BRANCH;
    }
    if (strncmp(mnemonic, "ldr", 3) == 0 || strncmp(mnemonic, "str", 3) == 0 || strncmp(mnemonic, "ldm", 3) == 0 ||
        strncmp(mnemonic, "stm", 3) == 0 || is_form_of(mnemonic, "push") || is_form_of(mnemonic, "pop")) {
        /* A load into pc ("ldr pc, [sp], #4", "pop {r4, pc}") is a return or a jump. */
        const char *operands = disas + n;
        while (*operands != '\0' && *operands != ' ' && *operands != '\t') {
            ++operands; /* past the mnemonic's suffix (".w") */
        }
        while (*operands == ' ' || *operands == '\t') {
            ++operands;
        }
        if (mnemonic[0] != 's' && (strncmp(operands, "pc,", 3) == 0 || strstr(operands, "pc}") != NULL)) {
            return CLASS_BRANCH;
        }
        return CLASS_LOAD_STORE;
    }
    return CLASS_OTHER;
}

/* Builds the segment of tb's instructions [first, last) and registers it. */
static void add_segment(struct qemu_plugin_tb *tb, size_t first, size_t last)
{
    segment_t *seg = malloc(sizeof *seg + (last - first) * sizeof(share_t));
    struct qemu_plugin_insn *head = qemu_plugin_tb_get_insn(tb, first);
    size_t i;
    if (seg == NULL) {
        qemu_plugin_outs("insn_count: out of memory\n");
        abort();
    }
    seg->marker = marker_at(qemu_plugin_insn_vaddr(head));
    seg->n_insns = (uint32_t)(last - first);
    seg->n_shares = 0u;
    memset(seg->per_class, 0, sizeof seg->per_class);
    for (i = first; i < last; ++i) {
        const struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
        const uint32_t f = function_at(qemu_plugin_insn_vaddr(insn));
        char *disas = qemu_plugin_insn_disas(insn);
        ++seg->per_class[disas != NULL ? classify(disas) : CLASS_OTHER];
        g_free(disas);
        if (seg->n_shares > 0u && seg->shares[seg->n_shares - 1u].function == f) {
            ++seg->shares[seg->n_shares - 1u].n_insns;
        } else {
            seg->shares[seg->n_shares].function = f;
            seg->shares[seg->n_shares].n_insns = 1u;
            ++seg->n_shares;
        }
    }
    /* Segments live as long as QEMU may run the block: never freed. */
    qemu_plugin_register_vcpu_insn_exec_cb(head, segment_exec, QEMU_PLUGIN_CB_NO_REGS, seg);
}

static void tb_translated(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    const size_t n = qemu_plugin_tb_n_insns(tb);
    size_t first = 0u, i;
    (void)id;
    for (i = 1u; i < n; ++i) {
        if (marker_at(qemu_plugin_insn_vaddr(qemu_plugin_tb_get_insn(tb, i))) != MARK_NONE) {
            add_segment(tb, first, i);
            first = i;
        }
    }
    if (n > 0u) {
        add_segment(tb, first, n);
    }
}

static int by_count_desc(const void *a, const void *b)
{
    const function_t *x = a, *y = b;
    if (x->count != y->count) {
        return (x->count < y->count) ? 1 : -1;
    }
    return strcmp(x->name, y->name);
}

static void report(qemu_plugin_id_t id, void *userdata)
{
    FILE *out = NULL;
    char line[512];
    uint32_t i;
    (void)id;
    (void)userdata;
    if (g_out_path != NULL) {
        out = fopen(g_out_path, "w");
        if (out == NULL) {
            snprintf(line, sizeof line, "insn_count: cannot write %s\n", g_out_path);
            qemu_plugin_outs(line);
        }
    }
#define EMIT(...)                                                                                                      \
    do {                                                                                                               \
        snprintf(line, sizeof line, __VA_ARGS__);                                                                      \
        if (out != NULL) {                                                                                             \
            fputs(line, out);                                                                                          \
        } else {                                                                                                       \
            qemu_plugin_outs(line);                                                                                    \
        }                                                                                                              \
    } while (0)
    EMIT("periods %" PRIu64 "\n", g_periods);
    EMIT("sum %" PRIu64 "\n", g_sum);
    EMIT("mean %.3f\n", g_periods > 0u ? (double)g_sum / (double)g_periods : 0.0);
    EMIT("max %" PRIu64 "\n", g_max);
    EMIT("min %" PRIu64 "\n", g_periods > 0u ? g_min : 0u);
    EMIT("unmatched %" PRIu64 "\n", g_unmatched);
    qsort(g_functions, g_n_functions, sizeof *g_functions, by_count_desc);
    for (i = 0u; i < g_n_functions && g_functions[i].count > 0u; ++i) {
        EMIT("func %" PRIu64 " %s\n", g_functions[i].count, g_functions[i].name);
    }
    if (g_outside_count > 0u) {
        EMIT("func %" PRIu64 " (none)\n", g_outside_count);
    }
    for (i = 0u; i < N_CLASSES; ++i) {
        EMIT("class %" PRIu64 " %s\n", g_class_count[i], insn_class_names[i]);
    }
#undef EMIT
    if (out != NULL) {
        fclose(out);
    }
}

static int by_start(const void *a, const void *b)
{
    const function_t *x = a, *y = b;
    return (x->start > y->start) - (x->start < y->start);
}

/* Reads the "START END NAME" lines of path. Returns 0, or -1 with a message. */
static int load_functions(const char *path)
{
    FILE *in = fopen(path, "r");
    char name[256], msg[512];
    uint64_t start, end;
    uint32_t capacity = 0u, lineno = 0u;
    int fields;
    if (in == NULL) {
        snprintf(msg, sizeof msg, "insn_count: cannot read syms=%s\n", path);
        qemu_plugin_outs(msg);
        return -1;
    }
    while ((fields = fscanf(in, "%" SCNx64 " %" SCNx64 " %255s", &start, &end, name)) != EOF) {
        ++lineno;
        if (fields != 3 || end <= start) {
            snprintf(msg, sizeof msg, "insn_count: %s line %u: expected \"START END NAME\" with END > START\n", path,
                     lineno);
            qemu_plugin_outs(msg);
            fclose(in);
            return -1;
        }
        if (g_n_functions == capacity) {
            capacity = capacity ? 2u * capacity : 256u;
            function_t *grown = realloc(g_functions, capacity * sizeof *g_functions);
            if (grown == NULL) {
                qemu_plugin_outs("insn_count: out of memory\n");
                fclose(in);
                return -1;
            }
            g_functions = grown;
        }
        g_functions[g_n_functions].start = start;
        g_functions[g_n_functions].end = end;
        g_functions[g_n_functions].name = strdup(name);
        g_functions[g_n_functions].count = 0u;
        ++g_n_functions;
    }
    fclose(in);
    qsort(g_functions, g_n_functions, sizeof *g_functions, by_start);
    for (lineno = 1u; lineno < g_n_functions; ++lineno) {
        if (g_functions[lineno].start < g_functions[lineno - 1u].end) {
            snprintf(msg, sizeof msg, "insn_count: %s: %s overlaps %s\n", path, g_functions[lineno].name,
                     g_functions[lineno - 1u].name);
            qemu_plugin_outs(msg);
            return -1;
        }
    }
    return 0;
}

/* Parses "key=ADDR"; returns 0, or -1 when value is not a number. */
static int parse_addr(const char *value, uint64_t *addr)
{
    char *rest = NULL;
    *addr = strtoull(value, &rest, 0);
    return (rest == value || *rest != '\0') ? -1 : 0;
}

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc, char **argv)
{
    int have_begin = 0, have_end = 0, i;
    char msg[512];
    (void)info;
    for (i = 0; i < argc; ++i) {
        const char *arg = argv[i];
        int bad = 0;
        if (strncmp(arg, "begin=", 6) == 0) {
            bad = parse_addr(arg + 6, &g_begin_addr);
            have_begin = !bad;
        } else if (strncmp(arg, "end=", 4) == 0) {
            bad = parse_addr(arg + 4, &g_end_addr);
            have_end = !bad;
        } else if (strncmp(arg, "syms=", 5) == 0) {
            bad = load_functions(arg + 5);
        } else if (strncmp(arg, "out=", 4) == 0) {
            g_out_path = arg + 4;
        } else {
            bad = 1;
        }
        if (bad) {
            snprintf(msg, sizeof msg, "insn_count: bad argument '%s' (begin=ADDR end=ADDR [syms=FILE] [out=FILE])\n",
                     arg);
            qemu_plugin_outs(msg);
            return -1;
        }
    }
    if (!have_begin || !have_end || g_begin_addr == g_end_addr) {
        qemu_plugin_outs("insn_count: needs begin=ADDR and end=ADDR, two different addresses\n");
        return -1;
    }
    qemu_plugin_register_vcpu_tb_trans_cb(id, tb_translated);
    qemu_plugin_register_atexit_cb(id, report, NULL);
    return 0;
}
