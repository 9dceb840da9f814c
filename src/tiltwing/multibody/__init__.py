"""tiltwing.multibody"""
