"""Cable models, one module each: straight, outlet (a straight cable over a swivelling outlet
pulley), pulley-wrapped, elastic catenary. Importing the package registers them, in this order
(:mod:`fastcdpr.cables.registry`); :mod:`fastcdpr.cables.model` is what a model provides."""

from fastcdpr.cables import straight, outlet, pulley, catenary  # noqa: F401, I001 (each registers its model)
