C     VLMFIX.F -- ADDITIONS TO THE 1990 LISTING, NONE OF WHICH CHANGES
C     ITS NUMERICS (SEE RESTORATION.MD, ROWS R-X1..R-X4):
C       BLOCK DATA VLMFXD  DEFAULT ITERATION CAP (19, AS PRINTED)
C       VLMANG             RECORDS THE LARGEST WAKE ANGLE OF A PASS
C       VLMRES             WRITES THE MACHINE-READABLE RESULT FILE
C
      BLOCK DATA VLMFXD
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      COMMON /VLMFIX/ NCMAX
      COMMON /VLMANR/ ANGMAX
      CHARACTER*512 RESFIL
      COMMON /VLMFXC/ RESFIL
      DATA NCMAX/19/
      DATA ANGMAX/0.0D0/
      DATA RESFIL/'result.txt'/
      END
C
      SUBROUTINE VLMANG(K,I,TL,TR)
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      COMMON /VLMANR/ ANGMAX
      IF (K .EQ. 1 .AND. I .EQ. 1) ANGMAX=0.0D0
      ANGMAX=MAX(ANGMAX,DABS(TL),DABS(TR))
      RETURN
      END
C
      SUBROUTINE VLMRES
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      INCLUDE 'BLOK.FOR'
      COMMON /VLMFIX/ NCMAX
      COMMON /VLMANR/ ANGMAX
      CHARACTER*512 RESFIL
      COMMON /VLMFXC/ RESFIL
      CHARACTER*3 CONV
      CHARACTER*(*) FR
      PARAMETER (FR='(A,ES25.17E3)')
      IU=21
      IF (NCOUNT .LT. NCMAX) THEN
      CONV='yes'
      ELSE
      CONV='no'
      END IF
      OPEN(UNIT=IU,FILE=TRIM(RESFIL),STATUS='REPLACE',ACTION='WRITE')
      WRITE(IU,'(A)') 'schema=vlmfig-legacy-result/1'
      WRITE(IU,FR) 'alpha_deg=',ALPHA*180.D0/PI
      WRITE(IU,'(A,I0)') 'ige=',IGE
      WRITE(IU,FR) 'height=',HOVB
      WRITE(IU,FR) 'span=',BCROP
      WRITE(IU,FR) 'area=',AIREA
      WRITE(IU,FR) 'aspect_ratio=',BCROP*BCROP/AIREA
      WRITE(IU,FR) 'taper_ratio=',CT
      WRITE(IU,FR) 'notch_ratio=',CN
      DO 10 JM=1,LEEDS
      WRITE(IU,'(A,I0,A,ES25.17E3)') 'le_sweep_deg_',JM,'=',
     1 90.D0-SWEEP(JM)*180.D0/PI
   10 CONTINUE
      WRITE(IU,FR) 'CL_potential=',CLIFT
      WRITE(IU,FR) 'CL_vortex=',CLVORT
      WRITE(IU,FR) 'CL=',CLVORT+CLIFT
      WRITE(IU,FR) 'CM_potential=',PPIT
      WRITE(IU,FR) 'CM_vortex=',VPIT
      WRITE(IU,FR) 'CM=',PITMOM
      WRITE(IU,FR) 'Kp=',TOTKP
      WRITE(IU,FR) 'Kv=',TOTKV
      WRITE(IU,'(A,I0)') 'nchord=',NCHORD
      WRITE(IU,'(A,I0)') 'nspan=',NSPAN
      WRITE(IU,'(A,I0)') 'nwake=',NWAKE
      WRITE(IU,'(A,I0)') 'ncount=',NCOUNT
      WRITE(IU,'(A,I0)') 'iterations=',NCOUNT/2
      WRITE(IU,'(A,I0)') 'ncmax=',NCMAX
      WRITE(IU,'(A,A)') 'converged=',TRIM(CONV)
      WRITE(IU,FR) 'residual_deg=',ANGMAX*180.D0/PI
      WRITE(IU,'(A,I0)') 'ier=',IER
      DO 30 J=1,NSPAN
      WRITE(IU,'(A,I0,A,ES25.17E3)') 'wi_',J,'=',WI(J)
      DO 20 L=1,NCHORD
      WRITE(IU,'(A,I0,A,I0,A,ES25.17E3)') 'gamma_',L,'_',J,'=',
     1 GAMMA(L,J)
   20 CONTINUE
   30 CONTINUE
      CLOSE(IU)
      RETURN
      END
