C
      ALPHA=(PI/180.)*24.
C     IGE=2
      IGE=4
      HOVB=.1
      DI=-.10*(PI/180.)
      CO(1)=1.0
      CT=0.0
      CN=0.0
C     CBAR=(2./3.)*CO(1)
      CBAR=CO(1)
C     CMOM=CO(1)/2.
      CMOM=0.0
C
      LEEDS=1
C     SWEEP(1)=(PI/180.)*(90.0-45.000)
C     SWEEP(1)=(PI/180.)*(90.0-48.814)
C     SWEEP(1)=(PI/180.)*(90.0-53.1301)
C     SWEEP(1)=(PI/180.)*(90.0-57.995)
C     SWEEP(1)=(PI/180.)*(90.0-63.435)
C     SWEEP(1)=(PI/180.)*(90.0-69.444)
C     SWEEP(1)=(PI/180.)*(90.0-75.9368)
      SWEEP(1)=(PI/180.)*(90.0-70.0)
C     SWEEP(1)=(PI/180.)*(90.0-89.0)
C
      NTREDS=1
      TWEEP(1)=(PI/180.)*0.
      SPOCK=.20
C     !!!SINCE TWEEP<.001!!!ALWAYS NEED THIS??
C
      NLEFL=0
C
      NTEFL=1
      ILINTI(1)=1
      ILINTO(1)=5
      TFANG(1)=0.0
      TFLSWE(1)=0.0
      TFINX(1)=1.0
      TFINY(1)=0.0
      TOUTX(1)=.88
      TOUTY(1)=.3203
      ITEFLEC(1)=1
      DELTE(1)=(PI/180.)*8.5
C
      NUMEDGL=1
