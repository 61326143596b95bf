"""Cable models, one module each: straight, outlet (a straight cable over a swivelling outlet
pulley), pulley-wrapped, elastic catenary. Importing the package registers them, in this order
(:mod:`fastcdpr.core.cables.registry`); :mod:`fastcdpr.core.cables.model` is what a model provides."""

from fastcdpr.core.cables import straight, outlet, pulley, catenary  # noqa: F401, I001 (each registers its model)
