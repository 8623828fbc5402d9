/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Bare-metal start-up for the Cortex-M4F instruction-count benchmark
 * (tools/m4count): a vector table, a reset handler that copies .data, zeroes
 * .bss and enables the FPU (CPACR), then main(); the end of main is a
 * breakpoint the emulator stops at. The markers gw_m4_begin()/gw_m4_end() are
 * empty out-of-line functions whose addresses the counting script hooks.
 */
#include <stdint.h>

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
int main(void);
void gw_m4_reset(void);
void gw_m4_fault(void);
void gw_m4_begin(unsigned region);
void gw_m4_end(unsigned region);
void gw_m4_exit(int code);

__attribute__((noinline, used)) void gw_m4_begin(unsigned region)
{
    __asm volatile("" : : "r"(region) : "memory");
}

__attribute__((noinline, used)) void gw_m4_end(unsigned region)
{
    __asm volatile("" : : "r"(region) : "memory");
}

__attribute__((noinline, used, noreturn)) void gw_m4_exit(int code)
{
    __asm volatile("mov r0, %0\n\tbkpt #0" : : "r"(code) : "r0");
    for (;;) {
    }
}

__attribute__((noreturn)) void gw_m4_fault(void)
{
    gw_m4_exit(-1);
}

__attribute__((noreturn)) void gw_m4_reset(void)
{
    uint32_t *src = &_sidata, *dst = &_sdata;
    while (dst < &_edata) *dst++ = *src++;
    for (dst = &_sbss; dst < &_ebss; ++dst) *dst = 0;
    /* CPACR: full access to CP10 and CP11 (the FPU) */
    *(volatile uint32_t *)0xE000ED88u |= (0xFu << 20);
    __asm volatile("dsb\n\tisb" ::: "memory");
    gw_m4_exit(main());
}

struct gw_m4_vector_table {
    uint32_t *initial_sp;
    void (*handler[15])(void);
};
__attribute__((section(".isr_vector"), used)) const struct gw_m4_vector_table gw_m4_vectors = {
    &_estack,
    {gw_m4_reset, gw_m4_fault, gw_m4_fault, gw_m4_fault, gw_m4_fault, gw_m4_fault, 0, 0, 0, 0, gw_m4_fault,
     gw_m4_fault, 0, gw_m4_fault, gw_m4_fault}};

/* newlib-nano's syscalls are never reached by the runtime tier (it does no
 * I/O); these satisfy the linker for libm's error paths only. */
void _exit(int code);
void _exit(int code)
{
    gw_m4_exit(code);
}
