# Upgraded feed mechanism (papers/000): tilt limits, optimisation, disturbance.
UFM = config["ufm"]


rule ufm_phimax:
    """phi_max(theta) of the preliminary design, exact search and PSO (Fig. 4, eq. (14))."""
    output:
        "results/ufm/phimax_preliminary.parquet",
    params:
        model=UFM["model"],
        design=UFM["designs"]["preliminary"],
        search=UFM["phimax"],
    log:
        "results/logs/ufm_phimax.log",
    script:
        "../scripts/ufm_phimax.py"


rule ufm_fig04:
    """Fig. 4: polar plot of phi_max(theta) with phi_Max marked."""
    input:
        rules.ufm_phimax.output,
    output:
        figure("ufm_fig04_phimax"),
    log:
        "results/logs/ufm_fig04.log",
    script:
        "../scripts/ufm_fig04.py"
