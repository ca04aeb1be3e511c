/* bench_markers.h - the two calls that bound one control period of the
 * bench image. They do nothing; their entry addresses, read from the image's
 * symbol table, tell the QEMU instruction-count plugin (bench/qemu_insn)
 * where a period begins and where it ends. */
#ifndef NSNT_BENCH_MARKERS_H
#define NSNT_BENCH_MARKERS_H

/* Called right before the period's work. */
void nsnt_bench_period_begin(void);

/* Called right after it. */
void nsnt_bench_period_end(void);

#endif
