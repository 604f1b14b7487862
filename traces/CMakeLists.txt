# trace writers
