# Validation case `creep_cracked_plate`: the seed's creep fracture of a centre-cracked plate
# through the CLI (material "creep", a crack, bonds that break). No reference: measured lines.
ryushi_validation_case(creep_cracked_plate)
