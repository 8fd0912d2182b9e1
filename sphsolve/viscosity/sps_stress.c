#include "sps_stress.h"

#include "../parallel.h"

void sps_stresses_range(struct sph_run *run, size_t lo, size_t hi)
{
    struct sph_particles *p = &run->p;
    const struct sph_params *k = &run->par;
#pragma omp simd
    for (size_t i = lo; i < hi; i++) {
        const sph_real dudx = p->dudx[i], dudz = p->dudz[i];
        const sph_real dwdx = p->dwdx[i], dwdz = p->dwdz[i];
        const sph_real shear = dudz + dwdx;
        /* 2 S_ij S_ij, in the legacy's order */
        const sph_real prr = R(2.0) * (dudx * dudx + dwdz * dwdz) + shear * shear;
        const sph_real nu_t = k->smag * r_sqrt(prr);
        const sph_real div_u = dudx + dwdz;
        const sph_real iso = k->two_thirds * nu_t * div_u;
        const sph_real blin = k->blin_const * prr;
        const sph_real txx = R(2.0) * nu_t * dudx - iso - blin;
        const sph_real txz = nu_t * shear;
        const sph_real tzz = R(2.0) * nu_t * dwdz - iso - blin;
        const sph_real one_over_rho = R(1.0) / p->rho[i];
        p->txx[i] = txx * one_over_rho;
        p->txz[i] = txz * one_over_rho;
        p->tzz[i] = tzz * one_over_rho;
    }
}

void sps_stresses(struct sph_run *run)
{
    const size_t n = run->p.n, nb = (size_t)run->par.nb;
#pragma omp parallel
    {
        size_t a, b;
        sph_share(&run->shares, nb, n, &a, &b);
        sps_stresses_range(run, a, b);
    }
}
