# FMI 2.0 export layer: see issue 3
