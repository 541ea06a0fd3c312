<?xml version="1.0" encoding="UTF-8"?>
<stages version="2"><stage name="s"><play skeleton="k"/></stage></stages>