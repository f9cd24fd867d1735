"""The rates loop's per-pair reciprocals from one division (``backends.cpu.pair_reciprocals``)
against the four divisions they replace."""
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from slamsph.backends.cpu import pair_reciprocals

# ranges of the solver's runs: r^2 + eta^2 from eta^2 = 0.01 h^2 (h ~ 1e-4..1e-1 m) to the
# support's (2h)^2; densities around 1000 kg/m^3 (Tait, Mach 0.1: within a few per cent;
# wider here); masses rho0 dx^2
r2e_values = st.floats(1e-10, 1e-1)
rho_values = st.floats(500.0, 2000.0)
mass_values = st.floats(1e-8, 10.0)
# distances from the loop's floor (1e-12 h) to beyond the support
r_values = st.floats(1e-16, 1.0)


@settings(max_examples=300, deadline=None)
@given(r2e_values, rho_values, rho_values, mass_values, r_values)
def test_one_division_gives_the_four_within_a_few_ulp(r2e, rho_i, rho_j, m_j, r):
    ir2e, irs, vj, ir = pair_reciprocals(r2e, rho_i, rho_j, m_j, r)
    for got, want in ((ir2e, 1.0 / r2e), (irs, 1.0 / (rho_i + rho_j)), (vj, m_j / rho_j),
                      (ir, 1.0 / r)):
        assert abs(got - want) <= 8 * np.finfo(float).eps * abs(want)
