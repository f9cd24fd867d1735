"""The references the validation report cites, with where their data lie in the package."""

SOURCES = {
    "similarity": "similarity solution of constant-speed wedge entry without gravity (Dobrovol'skaya 1969, "
                  "J. Fluid Mech. 36:805; Zhao & Faltinsen 1993, J. Fluid Mech. 246:593), computed by "
                  "slamsph.theory.similarity",
    "wagner": "Wagner (1932), spray root z = (pi/2) V tau",
    "kleefsman": "Kleefsman et al. (2005), J. Comput. Phys. 206:363, MARIN experiment water heights "
                 "(slamsph/data/reference/dam_break/kleefsman2005_heights_100hz.csv)",
    "martin_moyce": "Martin & Moyce (1952), Phil. Trans. R. Soc. A 244:312, Fig. 3, n^2 = 2 (digitized; "
                    "slamsph/data/reference/dam_break)",
    "koshizuka_oka": "Koshizuka & Oka (1996), Nucl. Sci. Eng. 123:421, experiment and MPS front (digitized)",
}
