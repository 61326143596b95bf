"""Cable models: straight, pulley-wrapped, elastic catenary."""
