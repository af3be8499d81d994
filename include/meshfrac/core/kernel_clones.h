#ifndef meshfrac_core_kernel_clones_h
#define meshfrac_core_kernel_clones_h

/**
 * @file
 * MESHFRAC_KERNEL_CLONES marks a function of the explicit step's innermost
 * loops for function multi-versioning: with GCC on x86-64 the compiler
 * emits a portable clone and one for x86-64-v4 (AVX-512: 32 vector
 * registers) and the loader picks the one the CPU runs, so the default
 * binary stays portable (doc/explicit.md, "Kernels").
 *
 * The library is compiled with -ffp-contract=off (CMakeLists.txt): no clone
 * fuses a multiply and an add, so every clone rounds as the portable one and
 * the results do not depend on the CPU (benchmarks/kernel_clones/run.sh checks
 * it bitwise).
 * The CMake option MESHFRAC_KERNEL_CLONES=OFF leaves the marker empty.
 */
#if defined(MESHFRAC_WITH_KERNEL_CLONES) && defined(__GNUC__) && \
  !defined(__clang__) && defined(__x86_64__)
#  define MESHFRAC_KERNEL_CLONES \
    __attribute__((target_clones("arch=x86-64-v4", "default")))
#else
#  define MESHFRAC_KERNEL_CLONES
#endif

#endif
