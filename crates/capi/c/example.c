/* A C bench against the model through the C ABI (docs/verification.md, "C"): thesis
 * region 1 (5.2.1, a horizontal 3 x 3 grid at z = 0.5) as one transaction, then clock by
 * clock, then through the loadable unit's ports; and the error codes. Exits non-zero on
 * the first check that fails.
 *   cargo build --release -p normal-rtl-capi
 *   gcc -std=c11 -I crates/capi/include crates/capi/c/example.c \
 *       target/release/libnormal_rtl_capi.a -lpthread -ldl -lm -o example && ./example */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "normal_rtl.h"

static int failures = 0;
#define CHECK(cond)                                                             \
    do {                                                                        \
        if (!(cond)) {                                                          \
            fprintf(stderr, "example.c:%d: failed: %s\n", __LINE__, #cond);     \
            failures++;                                                         \
        }                                                                       \
    } while (0)

static float as_float(uint32_t w) {
    float f;
    memcpy(&f, &w, sizeof f);
    return f;
}

static uint32_t bits(float f) {
    uint32_t w;
    memcpy(&w, &f, sizeof w);
    return w;
}

int main(void) {
    /* Region 1: x, y in {0, 0.2083, 0.4167} (ROM order 3 x row + column), z = 0.5. */
    const float c[3] = {0.0f, 0.208333f, 0.416667f};
    float points[27];
    for (int i = 0; i < 9; i++) {
        points[3 * i] = c[i / 3];
        points[3 * i + 1] = c[i % 3];
        points[3 * i + 2] = 0.5f;
    }

    /* The thesis's configuration. */
    NrtlUnit *unit = NULL;
    CHECK(nrtl_unit_new("", &unit) == NRTL_OK && unit != NULL);

    /* One transaction: nine points in, the result out. */
    NrtlResult r;
    CHECK(nrtl_untimed(unit, points, &r) == NRTL_OK);
    CHECK(r.status == NRTL_STATUS_OK);
    CHECK(strcmp(nrtl_status_name(r.status), "ok") == 0);
    CHECK(r.k == 9); /* all nine points lie within d_THR = 0.3 m of the centroid */
    /* A horizontal plane: the normal is (0, 0, +-1). */
    CHECK(fabsf(fabsf(as_float(r.nz)) - 1.0f) < 1e-4f);
    CHECK(fabsf(as_float(r.nx)) < 1e-3f && fabsf(as_float(r.ny)) < 1e-3f);

    /* Clock by clock: thesis 5.3, the centroid is registered on the 104th edge. */
    CHECK(nrtl_load_points(unit, points) == NRTL_OK);
    CHECK(nrtl_reset(unit) == NRTL_OK);
    CHECK(nrtl_tick(unit, 104) == NRTL_OK);
    uint32_t xc = 0;
    CHECK(nrtl_read(unit, "XC", &xc) == NRTL_OK);
    double mean = 0;
    for (int i = 0; i < 9; i++) mean += points[3 * i] / 9.0;
    CHECK(fabs(as_float(xc) - mean) < 1e-6);
    uint32_t load = 2;
    CHECK(nrtl_read(unit, "LOAD_XC", &load) == NRTL_OK && load == 0);
    NrtlResult stepped;
    CHECK(nrtl_run_to_done(unit, 100000, &stepped) == NRTL_OK);
    CHECK(nrtl_is_done(unit) == 1);
    /* The untimed model and the clocked unit: the same bits, the same cycles. */
    CHECK(memcmp(&stepped, &r, sizeof r) == 0);

    /* The loadable unit: the ROMs written through ports, a START pulse. */
    NrtlUnit *loadable = NULL;
    CHECK(nrtl_unit_new("--rom-ports", &loadable) == NRTL_OK);
    CHECK(nrtl_set_port(loadable, "ROM_WE", 1) == NRTL_OK);
    for (uint32_t a = 0; a < 9; a++) {
        nrtl_set_port(loadable, "ROM_ADDR", a);
        nrtl_set_port(loadable, "ROM_X", bits(points[3 * a]));
        nrtl_set_port(loadable, "ROM_Y", bits(points[3 * a + 1]));
        nrtl_set_port(loadable, "ROM_Z", bits(points[3 * a + 2]));
        nrtl_tick(loadable, 1);
    }
    nrtl_set_port(loadable, "ROM_WE", 0);
    nrtl_set_port(loadable, "START", 1);
    nrtl_tick(loadable, 1);
    nrtl_set_port(loadable, "START", 0);
    uint64_t edges = 0;
    while (!nrtl_is_done(loadable) && edges < 100000) {
        nrtl_tick(loadable, 1);
        edges++;
    }
    CHECK(edges == r.cycles); /* counted from START, the generics unit's cycles */
    uint32_t nz = 0;
    CHECK(nrtl_read(loadable, "NZ", &nz) == NRTL_OK && nz == r.nz);

    /* Errors: a code, and a message naming what is wrong. */
    NrtlUnit *bad = unit;
    CHECK(nrtl_unit_new("--n-maks 64", &bad) == NRTL_ERR_CONFIG && bad == NULL);
    CHECK(strstr(nrtl_last_error(), "n-max") != NULL);
    CHECK(nrtl_unit_new("--n-max 999", &bad) == NRTL_ERR_CONFIG);
    CHECK(strstr(nrtl_last_error(), "N_MAX") != NULL);
    CHECK(nrtl_read(unit, "XCC", &xc) == NRTL_ERR_NAME);
    CHECK(strstr(nrtl_last_error(), "XC") != NULL);
    CHECK(nrtl_untimed(NULL, points, &r) == NRTL_ERR_NULL);
    CHECK(nrtl_set_port(unit, "START", 1) == NRTL_ERR_VALUE); /* no ports without --rom-ports */
    CHECK(strstr(nrtl_last_error(), "--rom-ports") != NULL);
    CHECK(nrtl_set_port(loadable, "ROM_ADDR", 16) == NRTL_ERR_VALUE);
    CHECK(nrtl_vhpi_result(99, 0) == -1);

    nrtl_unit_free(unit);
    nrtl_unit_free(loadable);
    nrtl_unit_free(NULL);
    if (failures) {
        fprintf(stderr, "example.c: %d checks failed\n", failures);
        return 1;
    }
    printf("example.c: every check passed (region 1: N = (%08X, %08X, %08X), K = %u, %llu cycles)\n",
           r.nx, r.ny, r.nz, r.k, (unsigned long long)r.cycles);
    return 0;
}
