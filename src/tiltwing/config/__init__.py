"""tiltwing.config"""
