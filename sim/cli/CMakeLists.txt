# rg1 tool
